// OSMesa backend of GlContext. This file includes <GL/osmesa.h> (and so <GL/gl.h>) and makes no GL calls;
// drawing code uses gl_headers.hpp only.
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "ccsim/render/renderer.hpp"
#include "gl_context.hpp"

namespace ccsim::render::detail {
namespace {

// The default framebuffer is never drawn to (everything goes through FBOs), so keep it tiny.
constexpr int kDefaultFramebufferSide = 16;

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(4 * kDefaultFramebufferSide * kDefaultFramebufferSide) {
    // Mesa's shader cache would otherwise write to $HOME/.cache; keep an explicit user choice.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    checkGalliumDriverEnv();
    const std::array<int, 15> attribs{OSMESA_FORMAT, OSMESA_RGBA,
                                      OSMESA_DEPTH_BITS, 24,
                                      OSMESA_STENCIL_BITS, 8,
                                      OSMESA_ACCUM_BITS, 0,
                                      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                      OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                      OSMESA_CONTEXT_MINOR_VERSION, 3,
                                      0};
    context_ = OSMesaCreateContextAttribs(attribs.data(), nullptr);
    if (context_ == nullptr) {
      throw RenderError("OSMesaCreateContextAttribs failed for a core-profile 3.3 context with depth 24 and "
                        "stencil 8 bits (is libOSMesa built with llvmpipe?)");
    }
  }
  // The context is released, not destroyed: OSMesaDestroyContext (Mesa 22.3, llvmpipe) crashes now and then
  // under load (a call through a bad pointer inside it; seen in parallel test runs, also after unbinding
  // first). The Renderer deletes its GL objects before this runs; what the context itself holds is
  // reclaimed with the process. Recycling contexts instead leaked GL state between renderers.
  ~OsMesaContext() override { OsMesaContext::release(); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void makeCurrent() override {
    if (OSMesaGetCurrentContext() == context_) return;
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kDefaultFramebufferSide,
                          kDefaultFramebufferSide) == 0) {
      throw RenderError("OSMesaMakeCurrent failed");
    }
  }
  void release() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  std::string backendName() const override { return "osmesa"; }

 private:
  std::vector<std::uint8_t> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace ccsim::render::detail
