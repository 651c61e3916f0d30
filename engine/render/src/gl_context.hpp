#pragma once
// A headless GL context behind a small interface, so an EGL (surfaceless) backend can replace OSMesa
// (removed from Mesa 25.1) without touching the drawing code.
#include <memory>
#include <string>

namespace ccsim::render::detail {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Binds the context to the calling thread; all GL calls of one Renderer happen between this and the
  // next makeCurrent of another context. Throws RenderError.
  virtual void makeCurrent() = 0;
  // Unbinds the context from the calling thread (if bound there), so that another thread may bind it.
  virtual void release() = 0;
  virtual std::string backendName() const = 0;
};

// Core profile >= 3.3 with depth 24 / stencil 8 on its (tiny) default framebuffer; drawing goes to FBOs.
// Sets MESA_SHADER_CACHE_DISABLE=true (unless already set) before creating it. Throws RenderError.
std::unique_ptr<GlContext> createOsMesaContext();

// Checks GALLIUM_DRIVER before context creation: an unknown name segfaults inside Mesa.
void checkGalliumDriverEnv();

}  // namespace ccsim::render::detail
