#pragma once
// GL-free description of a 2-D line plot: axes with ticks, labels with units, a legend and series.
// Drawn by the renderer with ImGui's draw lists, both as overlay panels over a scene frame and as
// standalone plot images (Renderer::renderPlots), and laid out for the vector figures (engine/figures).
// The tick rule here is every figure's: the renderer's, the vector figures' and the campaign's SVG plots.
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace ccsim::plot {

struct Series {
  std::string label;                    // legend entry ("" : not in the legend)
  std::vector<float> x, y;              // same length; non-finite points break the line
  std::array<float, 4> color_rgba{1, 1, 1, 1};
  float width_px = 2.0f;
  bool dashed = false;                  // e.g. the desired force f_d
};

enum class Theme { Dark, Light };   // Dark: translucent over a scene; Light: white paper figures

struct Panel {
  // Placement in pixels of the target image; (x, y) is the top-left corner.
  float x_px = 0, y_px = 0, width_px = 400, height_px = 250;
  std::string title;                    // e.g. "contact force"
  std::string x_label = "t (s)";        // with units
  std::string y_label;                  // with units, e.g. "F (N)"
  std::vector<Series> series;
  // Axis ranges; NaN: from the data (y padded by 8 %, x tight). A range of zero width is widened.
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
  double cursor_x = std::numeric_limits<double>::quiet_NaN();  // a vertical "now" line; NaN: none
  std::string no_data_text = "no data";  // drawn centred when no series has a point
  Theme theme = Theme::Dark;
  float font_scale = 1.0f;               // relative to the renderer's font size
};

// The data window a panel shows: its series' range (every finite point), padded by 8 % in y, x tight, or the panel's
// limits where set; [0, 1]² without data; a range of zero width widened (by 10 % of its value, or to ±1 about 0).
struct Window {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool has_data = false;
};
Window dataWindow(const Panel& panel);

// Nice tick positions (1, 2, 5 × 10^k) covering [lo, hi] with about `target` ticks (at most 100), never fewer than two
// for a range lo < hi (the step is refined until two fit), and their step into *step (0 when there are none).
std::vector<double> niceTicks(double lo, double hi, int target, double* step = nullptr);
// Tick label text with the precision the step needs ("0.05", "1.5", "200").
std::string tickLabel(double value, double step);

}  // namespace ccsim::plot
