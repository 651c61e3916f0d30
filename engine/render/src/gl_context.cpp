#include "gl_context.hpp"

#include <cstdlib>
#include <string>

#include "ccsim/render/renderer.hpp"

namespace ccsim::render::detail {

void checkGalliumDriverEnv() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver == nullptr || *driver == '\0') return;
  const std::string name(driver);
  if (name != "llvmpipe" && name != "softpipe") {
    throw RenderError("GALLIUM_DRIVER='" + name +
                      "' is not a software driver ccsim supports (llvmpipe or softpipe); unset it");
  }
}

}  // namespace ccsim::render::detail
