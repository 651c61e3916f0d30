#pragma once
// The figures (plots/) as drawing primitives: the layout of plot::Panel's axes, ticks, legend and series
// computed once, in page pixels (origin top left, y down), for the vector writers (plot_svg.hpp, plot_pdf.hpp)
// to print each in its own format. GL-free; part of ccsim_scene.
#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "ccsim/plot/plot.hpp"

namespace ccsim::figures::vector {

using Rgb = std::array<int, 3>;  // 0..255 each

enum class Anchor { Start, Middle, End };  // where x sits on the text's advance: its left end, middle, right end

struct Text {
  double x = 0, y = 0;  // px; y is the baseline
  double size = 0;      // font size, px
  Anchor anchor = Anchor::Start;
  Rgb fill{};
  std::string text;     // UTF-8
};

struct Line {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  Rgb stroke{};
  double width = 0;     // px; 0: the format's default (1 px)
  double opacity = 1;   // stroke opacity, 0..1
  bool dashed = false;  // 6 on, 4 off (px)
};

struct Polyline {
  std::vector<std::pair<double, double>> points;  // px, one or more (a lone point draws nothing)
  Rgb stroke{};
  double width = 1;
  bool dashed = false;
};

struct Rect {
  double x = 0, y = 0, width = 0, height = 0;  // px, top-left corner
};

struct Edges {
  double left = 0, top = 0, right = 0, bottom = 0;  // px
};

// One panel: its frame, then `marks` (title, legend, y label, grid, tick labels, x label) in drawing order; when
// `plotted`, the axes (left and bottom edges of `plot`) and the series' polylines clipped to `plot`, and
// `no_data` when no series has a point.
struct Panel {
  Rect frame;
  double corner_radius = 6;
  Rgb frame_fill{255, 255, 255}, frame_stroke{200, 202, 208};
  std::vector<std::variant<Text, Line>> marks;
  bool plotted = false;  // false: the plot area is under 8 px, nothing after `marks`
  Edges plot;            // the plot area and clip rectangle
  Rgb axis_stroke{60, 62, 70};
  std::vector<Polyline> polylines;  // per series, split at non-finite points
  bool has_no_data = false;
  Text no_data;
};

struct Figure {
  int width_px = 0, height_px = 0;
  Rgb background{255, 255, 255};
  bool has_title = false;
  Text title;
  std::vector<Panel> panels;
};

// The layout of `panels` on a width x height px page, `title` at the top left: the renderer's axis rules, ticks
// and legend wrapping (engine/render/src/plot_draw.cpp), text widths estimated at 0.56 em a character.
Figure layoutFigure(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                    const std::string& title);

}  // namespace ccsim::figures::vector
