#pragma once
// Fig. 8's layout (outputs.fig8): panel size, grid, gutters, captions, from the scenario alone, so that it is tested
// without a renderer. The ccsim_frames module draws the panels where it says (engine/sim/src/fig8.cpp).
#include <cstddef>
#include <string>

#include "ccsim/scenario/scenario.hpp"

namespace ccsim::scene {

struct Fig8Layout {
  int panel_w = 0, panel_h = 0;  // every panel's size (px)
  int cols = 1, rows = 1;
  int gap = 4;                   // white gutter between panels (px)
  int width = 0, height = 0;     // the whole figure (px)
  int x0 = 0;                    // the grid's left edge: width_px's remainder is split either side
  float font_px = 0;             // the captions' size
  bool own_renderer = false;     // panels not at the frames' size or font: fig8 needs its own renderer
  int x(std::size_t i) const { return x0 + static_cast<int>(i % static_cast<std::size_t>(cols)) * (panel_w + gap); }
  int y(std::size_t i) const { return static_cast<int>(i / static_cast<std::size_t>(cols)) * (panel_h + gap); }
};

// `panels` panels of the scenario's Fig. 8. With the defaults: one row of render.width x render.height panels and a
// max(4, render.width / 160) px gutter (the figure of earlier versions, byte for byte).
Fig8Layout fig8Layout(const scenario::Scenario& s, std::size_t panels);

// Panel i's caption: outputs.fig8.labels[i] when given, else (a) initial position, (b) free-space motion, (c) contact
// ((c) no contact when `never_touched`), (d) captured, then (e), (f).
std::string fig8Label(const scenario::Scenario& s, std::size_t i, bool never_touched);

}  // namespace ccsim::scene
