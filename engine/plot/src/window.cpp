// The data window of a plot panel: one rule for the raster plots and the vector figures.
#include <algorithm>
#include <cmath>

#include "ccsim/plot/plot.hpp"

namespace ccsim::plot {
namespace {

void widen(double& lo, double& hi) {
  if (hi - lo > 1e-12 * std::max(1.0, std::fabs(lo))) return;
  const double pad = std::fabs(lo) > 1e-9 ? std::fabs(lo) * 0.1 : 1.0;  // a flat zero line: [-1, 1]
  lo -= pad;
  hi += pad;
}

}  // namespace

Window dataWindow(const Panel& p) {
  Window w;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, double(s.x[i]));
      x1 = std::max(x1, double(s.x[i]));
      y0 = std::min(y0, double(s.y[i]));
      y1 = std::max(y1, double(s.y[i]));
    }
  }
  w.has_data = x0 <= x1;
  if (w.has_data) {
    const double pad_y = 0.08 * (y1 - y0);
    w = {x0, x1, y0 - pad_y, y1 + pad_y, true};
  }
  if (std::isfinite(p.x_min)) w.x0 = p.x_min;
  if (std::isfinite(p.x_max)) w.x1 = p.x_max;
  if (std::isfinite(p.y_min)) w.y0 = p.y_min;
  if (std::isfinite(p.y_max)) w.y1 = p.y_max;
  widen(w.x0, w.x1);
  widen(w.y0, w.y1);
  return w;
}

}  // namespace ccsim::plot
