// The plot-only frame, the anti-aliasing rectangle, the MSAA resolve and FXAA, the read-back.
#include "renderer_impl.hpp"

namespace ccsim::render {

void Renderer::Impl::renderPlots(const std::vector<plot::Panel>& panels, const std::array<float, 3>& background_rgb,
                                 const std::vector<std::string>& caption_lines) {
  gl->makeCurrent();
  while (glGetError() != GL_NO_ERROR) {
  }
  // Plots only, straight into the single-sampled target: a plain background needs no multisampling, and ImGui
  // anti-aliases its own drawing.
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glViewport(0, 0, config.width, config.height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background_rgb[0], background_rgb[1], background_rgb[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  overlay->draw(caption_lines, panels, true);
  read(0.0);
}

std::array<int, 4> Renderer::Impl::edgeRect(const Mat4& view_proj, const Vec3& lo, const Vec3& hi,
                                            const std::vector<ScenePolyline>& polylines) const {
  Vec3 blo = lo, bhi = hi;
  for (const auto& line : polylines) {
    for (const auto& p : line.points_m) {
      for (int i = 0; i < 3; ++i) {
        blo[i] = std::min(blo[i], p[i]);
        bhi[i] = std::max(bhi[i], p[i]);
      }
    }
  }
  if (!(blo[0] <= bhi[0])) return {0, 0, 0, 0};  // nothing drawn but the table
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const double p[4] = {(corner & 1) ? bhi[0] : blo[0], (corner & 2) ? bhi[1] : blo[1], (corner & 4) ? bhi[2] : blo[2], 1.0};
    double c[4] = {0, 0, 0, 0};
    for (int row = 0; row < 4; ++row) {
      for (int k = 0; k < 4; ++k) c[row] += view_proj[k * 4 + row] * p[k];
    }
    if (!(c[3] > 1e-9)) return {0, 0, config.width, config.height};  // a corner behind the eye: filter all
    const double px = (c[0] / c[3] * 0.5 + 0.5) * config.width, py = (c[1] / c[3] * 0.5 + 0.5) * config.height;
    x0 = std::min(x0, px);
    y0 = std::min(y0, py);
    x1 = std::max(x1, px);
    y1 = std::max(y1, py);
  }
  constexpr double kMarginPx = 8.0;  // wide lines, and the filter's reach of a few pixels
  const int ix0 = static_cast<int>(std::clamp(std::floor(x0 - kMarginPx), 0.0, static_cast<double>(config.width)));
  const int iy0 = static_cast<int>(std::clamp(std::floor(y0 - kMarginPx), 0.0, static_cast<double>(config.height)));
  const int ix1 = static_cast<int>(std::clamp(std::ceil(x1 + kMarginPx), 0.0, static_cast<double>(config.width)));
  const int iy1 = static_cast<int>(std::clamp(std::ceil(y1 + kMarginPx), 0.0, static_cast<double>(config.height)));
  return {ix0, iy0, std::max(0, ix1 - ix0), std::max(0, iy1 - iy0)};
}

void Renderer::Impl::resolve(const std::array<int, 4>& aa_rect) {
  if (config.msaa_samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, config.width, config.height, 0, 0, config.width, config.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glViewport(0, 0, config.width, config.height);
  if (config.fxaa && aa_rect[2] > 0 && aa_rect[3] > 0) {
    // Copy the rectangle, then filter it back in place: the pass reads the copy, writes the frame. The copy
    // reaches further than the filter's reach (4.5 px) so the pass never reads what was not copied.
    const auto [x, y, w, h] = aa_rect;
    constexpr int kReachPx = 6;
    const int cx0 = std::max(0, x - kReachPx), cy0 = std::max(0, y - kReachPx);
    const int cx1 = std::min(config.width, x + w + kReachPx), cy1 = std::min(config.height, y + h + kReachPx);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, aa_fbo);
    glBlitFramebuffer(cx0, cy0, cx1, cy1, cx0, cy0, cx1, cy1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(fxaa_prog->id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, aa_tex);
    glUniform1i(fxaa_scene, 0);
    glUniform2f(fxaa_texel, 1.0f / static_cast<float>(config.width), 1.0f / static_cast<float>(config.height));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_SCISSOR_TEST);
  }
}

void Renderer::Impl::read(double t_s) {
  // Alpha is 1 everywhere without a fix-up pass: targets are cleared opaque, opaque draws write 1, and every
  // blended draw (transparent bodies, polylines, ImGui) keeps the destination's 1 (alpha blend ONE,
  // ONE_MINUS_SRC_ALPHA: a + 1 (1 - a) = 1). A masked full-frame clear cost 1.2 ms a 720p frame on llvmpipe.
  // tests/render (every pixel of the test scene) and the smoke test (snapshots, fig8) check it.
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glDisable(GL_SCISSOR_TEST);

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, config.width, config.height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", err);
    throw RenderError(std::string("GL error ") + buf + " while rendering frame at t=" + std::to_string(t_s));
  }
  // glReadPixels is bottom-up; Image is top-down.
  const std::size_t row_bytes = static_cast<std::size_t>(config.width) * 4;
  for (int y = 0; y < config.height; ++y) {
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row_bytes,
                readback.data() + static_cast<std::size_t>(config.height - 1 - y) * row_bytes, row_bytes);
  }
}

}  // namespace ccsim::render
