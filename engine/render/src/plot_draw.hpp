#pragma once
// Draws a plot::Panel into an ImGui draw list (shared by the overlay panels and the standalone plot images).
#include "ccsim/plot/plot.hpp"

struct ImDrawList;
struct ImFont;

namespace ccsim::render::detail {

// `font_px`: the renderer's font size; the panel's font_scale multiplies it.
void drawPlot(ImDrawList& list, ImFont* font, float font_px, const plot::Panel& panel);

}  // namespace ccsim::render::detail
