#include "ccsim/scene/fig8_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ccsim::scene {

Fig8Layout fig8Layout(const scenario::Scenario& s, std::size_t panels) {
  const auto& f = s.outputs.fig8;
  const int n = static_cast<int>(std::max<std::size_t>(panels, 1));
  Fig8Layout l;
  l.cols = f.columns > 0 ? std::min(f.columns, n) : n;
  l.rows = (n + l.cols - 1) / l.cols;
  if (f.width_px > 0) {
    // Gutters of ~1/480 of the figure (the default figure's 8 px in 3 x 1280 + 2 x 8), at least 4 px; even panel
    // sizes, the frames' aspect ratio.
    l.gap = std::max(4, f.width_px / 480);
    l.panel_w = std::max(2, (f.width_px - (l.cols - 1) * l.gap) / l.cols / 2 * 2);
    l.panel_h = std::max(2, static_cast<int>(std::lround(static_cast<double>(l.panel_w) * s.render.height / s.render.width / 2)) * 2);
    l.width = f.width_px;
    l.x0 = (l.width - (l.cols * l.panel_w + (l.cols - 1) * l.gap)) / 2;
  } else {
    l.gap = std::max(4, s.render.width / 160);
    l.panel_w = s.render.width;
    l.panel_h = s.render.height;
    l.width = l.cols * l.panel_w + (l.cols - 1) * l.gap;
  }
  l.height = l.rows * l.panel_h + (l.rows - 1) * l.gap;
  l.font_px = f.font_px > 0 ? static_cast<float>(f.font_px)
              : f.width_px > 0 ? std::max(10.0f, std::round(static_cast<float>(f.width_px) / 36.0f))
                               : 0.0f;  // 0: the frames' renderer's own size
  l.own_renderer = f.width_px > 0 || f.font_px > 0;
  return l;
}

std::string fig8Label(const scenario::Scenario& s, std::size_t i, bool never_touched) {
  const auto& labels = s.outputs.fig8.labels;
  if (i < labels.size()) return labels[i];
  static constexpr std::array<const char*, 6> kDefaults{"(a) initial position", "(b) free-space motion", "(c) contact",
                                                        "(d) captured", "(e)", "(f)"};
  // A run that never touched says so in (c) instead of calling its last frame "contact".
  if (i == 2 && never_touched) return "(c) no contact";
  return i < kDefaults.size() ? kDefaults[i] : "";
}

}  // namespace ccsim::scene
