#pragma once
// ccsim's shared modules (ccsim_frames, ccsim_log_hdf5, ccsim_compare_media; docs/architecture.md): opened on first
// use at their path in the build tree, never closed (their libraries' teardown is left to process exit), their entry
// points looked up by name. Failures are thrown as `Error`, the loading library's own error type, naming the module.
#include <dlfcn.h>

#include <cstring>
#include <string>

namespace ccsim::modules {

template <class Error>
class Module {
 public:
  // `what` names it in messages ("renderer module").
  Module(const char* path, const char* what) : path_(path), what_(what), handle_(dlopen(path, RTLD_NOW | RTLD_LOCAL)) {
    if (handle_ == nullptr) throw Error(std::string("cannot load the ") + what_ + " " + path_ + ": " + dlerror());
  }

  // The entry point `name` as a function pointer of type F.
  template <class F>
  F entry(const char* name) const {
    void* symbol = dlsym(handle_, name);
    if (symbol == nullptr)
      throw Error(std::string("the ") + what_ + " " + path_ + " has no " + name + ": " + dlerror());
    F f = nullptr;
    std::memcpy(&f, &symbol, sizeof f);  // POSIX: a data pointer from dlsym holds the function's address
    return f;
  }

 private:
  const char* path_;
  const char* what_;
  void* handle_;
};

}  // namespace ccsim::modules
