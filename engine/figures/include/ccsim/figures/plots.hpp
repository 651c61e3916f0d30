#pragma once
// Plots of a run from its telemetry: the live overlay panels and the standalone figures (plots/*.png,
// the paper's Figs. 4-7) are built here as GL-free plot::Panel descriptions and drawn by the
// renderer's one plotting code. Columns are looked up by name; an absent column is skipped, and a panel
// none of whose columns was logged is drawn with "no data: <columns> not logged".
#include <array>
#include <string>
#include <vector>

#include "ccsim/plot/plot.hpp"

namespace ccsim::figures {

// The telemetry rows, kept column by column (float) for plotting. `keep` (empty: every column) names the columns
// held; the others of a row are dropped on add(), so what a long run holds is only what its plots draw (for
// fig5b: 16 of its 53 columns). `expected_rows` reserves that many rows up front (no doubling slack).
class TelemetryStore {
 public:
  explicit TelemetryStore(std::vector<std::string> columns, const std::vector<std::string>& keep = {},
                          std::size_t expected_rows = 0);
  void add(const std::vector<double>& row);      // row in the constructor's column order; extra values are ignored
  const std::vector<float>* column(const std::string& name) const;  // nullptr: not logged
  double last(const std::string& name, double fallback) const;      // latest value, or fallback
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;       // the kept columns, in the row's order
  std::vector<std::size_t> source_;      // their index in a row
  std::vector<std::vector<float>> data_;
  std::size_t rows_ = 0;
};

// Panel kinds (the scenario's render.panels[].plot): force, ee_error, ee_error_x, ee_error_y,
// ee_angle_error, attitude_error, joint_torques, wheel_torques. Throws std::invalid_argument otherwise.
struct PanelOptions {
  double t_end_s = 1e300;     // only rows with t <= t_end_s (the live panels: the frame's time)
  double t_begin_s = -1e300;  // only rows with t >= t_begin_s (a figure's time window)
  double window_s = 0;        // > 0: only the last window_s seconds, axis fixed to that span
  // > 1: rows are taken in buckets of `stride` at fixed row indices (0, stride, 2 stride, ...: the curve does not
  // flicker as it grows), each bucket giving its lowest and highest row in time order, so a one-row spike is drawn
  // (fig5a's contact in the live force panel falls between sample rows). The newest row is always last.
  std::size_t stride = 1;
  // > 0: a series longer than this is cut to max_points by keeping the lowest and highest value of each of
  // max_points / 2 runs of consecutive rows (in time order), so a curve's extrema survive and its size (what the
  // renderer turns into vertices) is bounded however long the run. The figures set it from their width in pixels.
  std::size_t max_points = 0;
  plot::Theme theme = plot::Theme::Dark;
  std::string title_prefix;   // e.g. "(a) "
};
plot::Panel makePanel(const std::string& kind, const TelemetryStore& store, const PanelOptions& options);

// The panel kinds of the standalone figures (paperFigures).
std::vector<std::string> figureKinds();
// Of `columns`, those that panels of `kinds` draw, with t_s, phase and contact_force_N (the caption's phase and
// Fig. 8's times), in their order: what a TelemetryStore for those plots must keep.
std::vector<std::string> plotColumns(const std::vector<std::string>& columns, const std::vector<std::string>& kinds);

// A standalone figure: its file name under plots/ and its panels laid out in a width x height image.
struct Figure {
  std::string file;          // force.png, errors.png, torques.png
  std::string title;
  std::vector<plot::Panel> panels;
};
// window_s: [] the whole run, or [t0, t1] (outputs.plot_window_s); paper_titles: "Figs. 4/5: ..." (the paper's
// numbers) or plain titles (outputs.plot_titles).
struct FigureOptions {
  std::vector<double> window_s;
  bool paper_titles = true;
};
std::vector<Figure> paperFigures(const TelemetryStore& store, int width_px, int height_px, float font_px,
                                 const FigureOptions& options = {});

// Times of Fig. 8's panels (a) initial position, (b) free-space motion, (c) contact:
// from the `phase` column if logged (first contact at phase >= 0.5; (c) the middle of that first contact
// interval), else from contact_force_N > 0 ((c) the time of the largest force), else 0, duration/2, duration.
// (b) is half-way to the first contact. The returned `source` says which rule applied.
struct Fig8Times {
  std::array<double, 3> t_s{};
  std::string source;  // "phase", "contact_force_N", "fallback" or "scenario"
};
Fig8Times fig8Times(const TelemetryStore& store, double duration_s);

}  // namespace ccsim::figures
