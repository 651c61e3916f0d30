#pragma once
// GL-free description of a 2-D line plot: axes with ticks, labels with units, a legend and series.
// Drawn by the renderer with ImGui's draw lists, both as overlay panels over a scene frame and as
// standalone plot images (Renderer::renderPlots): one plotting code for both.
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace ccsim::render {

struct PlotSeries {
  std::string label;                    // legend entry ("" : not in the legend)
  std::vector<float> x, y;              // same length; non-finite points break the line
  std::array<float, 4> color_rgba{1, 1, 1, 1};
  float width_px = 2.0f;
  bool dashed = false;                  // e.g. the desired force f_d
};

enum class PlotTheme { Dark, Light };   // Dark: translucent over a scene; Light: white paper figures

struct PlotPanel {
  // Placement in pixels of the target image; (x, y) is the top-left corner.
  float x_px = 0, y_px = 0, width_px = 400, height_px = 250;
  std::string title;                    // e.g. "contact force"
  std::string x_label = "t (s)";        // with units
  std::string y_label;                  // with units, e.g. "F (N)"
  std::vector<PlotSeries> series;
  // Axis ranges; NaN: from the data (y padded by 8 %, x tight). A range of zero width is widened.
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
  double cursor_x = std::numeric_limits<double>::quiet_NaN();  // a vertical "now" line; NaN: none
  std::string no_data_text = "no data";  // drawn centred when no series has a point
  PlotTheme theme = PlotTheme::Dark;
  float font_scale = 1.0f;               // relative to the renderer's font size
};

// Nice tick positions (1, 2, 5 × 10^k) covering [lo, hi] with about `target` ticks (at most 100), never fewer than two
// for a range lo < hi (the step is refined until two fit), and their step into *step (0 when there are none).
// GL-free (ticks.cpp).
std::vector<double> niceTicks(double lo, double hi, int target, double* step = nullptr);
// Tick label text with the precision the step needs ("0.05", "1.5", "200").
std::string tickLabel(double value, double step);

}  // namespace ccsim::render
