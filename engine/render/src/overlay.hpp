#pragma once
// Dear ImGui overlay with its own ImGui context and the OpenGL3 backend (no platform backend).
#include <string>
#include <vector>

#include "ccsim/plot/plot.hpp"

struct ImGuiContext;

namespace ccsim::render::detail {

class Overlay {
 public:
  // Requires the renderer's GL context to be current. Throws RenderError (font missing or unreadable).
  Overlay(int width_px, int height_px, double fps, const std::string& font_path, float font_size_px);
  ~Overlay();  // requires the same GL context to be current
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Draws the plot panels, then the caption, into the currently bound framebuffer.
  // `caption_as_title`: the lines are drawn as plain dark text (a figure title on paper), not in a window.
  void draw(const std::vector<std::string>& caption_lines, const std::vector<plot::Panel>& panels = {},
            bool caption_as_title = false);

 private:
  ImGuiContext* context_ = nullptr;
  bool backend_ready_ = false;
};

}  // namespace ccsim::render::detail
