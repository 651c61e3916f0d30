// Finds the HDF5 side of log.h5 (the ccsim_log_hdf5 module, CCSIM_LOG_MODULE: its build-tree path) on first use.
#include <dlfcn.h>

#include <cstring>

#include "ccsim/log/run_log.hpp"

namespace ccsim::log {
namespace {

using OpenWriter = LogWriter* (*)(const std::filesystem::path&, const LogMeta&);
using Read = void (*)(const std::filesystem::path&, RunLog&);

void* module() {
  static void* const handle = [] {
    void* h = dlopen(CCSIM_LOG_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) throw LogError(std::string("cannot load the log module ") + CCSIM_LOG_MODULE + ": " + dlerror());
    return h;
  }();
  return handle;
}

template <typename F>
F entry(const char* name) {
  void* symbol = dlsym(module(), name);
  if (symbol == nullptr)
    throw LogError(std::string("the log module ") + CCSIM_LOG_MODULE + " has no " + name + ": " + dlerror());
  F f = nullptr;
  std::memcpy(&f, &symbol, sizeof f);  // POSIX: a data pointer from dlsym holds the function's address
  return f;
}

}  // namespace

std::unique_ptr<LogWriter> openLogWriter(const std::filesystem::path& path, const LogMeta& meta) {
  static const OpenWriter open = entry<OpenWriter>("ccsim_log_open_writer");
  return std::unique_ptr<LogWriter>(open(path, meta));
}

RunLog readLog(const std::filesystem::path& path) {
  static const Read read = entry<Read>("ccsim_log_read");
  RunLog log;
  read(path, log);
  return log;
}

}  // namespace ccsim::log
