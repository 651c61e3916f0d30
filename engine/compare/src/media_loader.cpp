#include <dlfcn.h>

#include <cstring>
#include <stdexcept>

#include "ccsim/compare/media.hpp"

namespace ccsim::compare {

// The media module (ccsim_compare_media, built beside this library: CCSIM_COMPARE_MEDIA_MODULE is its path in the
// build tree), loaded once per process and never unloaded, as FrameSink loads ccsim_frames.
const MediaBackend& mediaBackend() {
  using Entry = const MediaBackend* (*)();
  static const MediaBackend* backend = [] {
    void* module = dlopen(CCSIM_COMPARE_MEDIA_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr)
      throw std::runtime_error(std::string("cannot load the image module ") + CCSIM_COMPARE_MEDIA_MODULE + ": " +
                               dlerror());
    void* symbol = dlsym(module, "ccsim_compare_media_backend");
    if (symbol == nullptr)
      throw std::runtime_error(std::string("the image module ") + CCSIM_COMPARE_MEDIA_MODULE +
                               " has no ccsim_compare_media_backend: " + dlerror());
    Entry entry = nullptr;
    std::memcpy(&entry, &symbol, sizeof entry);  // POSIX: a data pointer from dlsym holds the function's address
    return entry();
  }();
  return *backend;
}

}  // namespace ccsim::compare
