#pragma once
// Plots of a run from its telemetry: the live overlay panels and the standalone figures (plots/*.png,
// the paper's Figs. 4-7) are built here as GL-free render::PlotPanel descriptions and drawn by the
// renderer's one plotting code. Columns are looked up by name; an absent column is skipped, and a panel
// none of whose columns was logged is drawn with "no data: <columns> not logged".
#include <array>
#include <string>
#include <vector>

#include "ccsim/render/plot.hpp"

namespace ccsim::sim {

// The telemetry rows, kept column by column (float) for plotting.
class TelemetryStore {
 public:
  explicit TelemetryStore(std::vector<std::string> columns);
  void add(const std::vector<double>& row);      // row in column order; extra values are ignored
  const std::vector<float>* column(const std::string& name) const;  // nullptr: not logged
  double last(const std::string& name, double fallback) const;      // latest value, or fallback
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<float>> data_;
  std::size_t rows_ = 0;
};

// Panel kinds (the scenario's render.panels[].plot): force, ee_error, ee_error_x, ee_error_y,
// ee_angle_error, attitude_error, joint_torques, wheel_torques. Throws std::invalid_argument otherwise.
struct PanelOptions {
  double t_end_s = 1e300;     // only rows with t <= t_end_s (the live panels: the frame's time)
  double window_s = 0;        // > 0: only the last window_s seconds, axis fixed to that span
  std::size_t stride = 1;     // use every stride-th row (rows are picked at fixed indices: no flicker)
  // > 0: a series longer than this is cut to max_points by keeping the lowest and highest value of each of
  // max_points / 2 runs of consecutive rows (in time order), so a curve's extrema survive and its size (what the
  // renderer turns into vertices) is bounded however long the run. The figures set it from their width in pixels.
  std::size_t max_points = 0;
  render::PlotTheme theme = render::PlotTheme::Dark;
  std::string title_prefix;   // e.g. "(a) "
};
render::PlotPanel makePanel(const std::string& kind, const TelemetryStore& store, const PanelOptions& options);

// A standalone figure: its file name under plots/ and its panels laid out in a width x height image.
struct Figure {
  std::string file;          // force.png, errors.png, torques.png
  std::string title;
  std::vector<render::PlotPanel> panels;
};
std::vector<Figure> paperFigures(const TelemetryStore& store, int width_px, int height_px, float font_px);

// Times of Fig. 8's panels (a) initial position, (b) free-space motion, (c) contact:
// from the `phase` column if logged (first contact at phase >= 0.5; (c) the middle of that first contact
// interval), else from contact_force_N > 0 ((c) the time of the largest force), else 0, duration/2, duration.
// (b) is half-way to the first contact. The returned `source` says which rule applied.
struct Fig8Times {
  std::array<double, 3> t_s{};
  std::string source;  // "phase", "contact_force_N", "fallback" or "scenario"
};
Fig8Times fig8Times(const TelemetryStore& store, double duration_s);

}  // namespace ccsim::sim
