#include <stdexcept>

#include "ccsim/compare/media.hpp"
#include "ccsim/modules/module.hpp"

namespace ccsim::compare {

// The media module (ccsim_compare_media, built beside this library: CCSIM_COMPARE_MEDIA_MODULE is its path in the
// build tree), loaded once per process and never unloaded, as FrameSink loads ccsim_frames.
const MediaBackend& mediaBackend() {
  using Entry = const MediaBackend* (*)();
  static const MediaBackend* backend =
      modules::Module<std::runtime_error>(CCSIM_COMPARE_MEDIA_MODULE, "image module")
          .entry<Entry>("ccsim_compare_media_backend")();
  return *backend;
}

}  // namespace ccsim::compare
