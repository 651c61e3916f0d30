// Axis ticks for every figure: the renderer's raster plots, the vector figures (engine/figures) and the campaign's
// SVG plots.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ccsim/plot/plot.hpp"

namespace ccsim::plot {

namespace {

std::vector<double> ticksFor(double lo, double hi, int target, double* step_out) {
  std::vector<double> ticks;
  if (step_out != nullptr) *step_out = 0;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
  if (step_out != nullptr) *step_out = step;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
    if (ticks.size() >= 100) break;
  }
  return ticks;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target, double* step_out) {
  if (step_out != nullptr) *step_out = 0;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || !(hi > lo) || target < 1) return {};
  // An axis reads only with two labelled ticks: a step that leaves one in the range (a ±0.43 curve at step 0.5 shows
  // a lone "0") is refined until two fit. A target of 3 always gives two: the 1-2-5 step is at most 1.43 R / target
  // for a range R, and a range of two steps holds two of its multiples.
  std::vector<double> ticks = ticksFor(lo, hi, target, step_out);
  for (int t = target + 1; ticks.size() < 2 && t <= target + 10; ++t) ticks = ticksFor(lo, hi, t, step_out);
  return ticks;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  if (step > 0 && std::isfinite(step)) decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";  // no "-0.00"
  return s;
}

}  // namespace ccsim::plot
