// Axis ticks for every figure (the raster plots here, the vector figures of engine/figures): GL-free.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ccsim/render/plot.hpp"

namespace ccsim::render {

std::vector<double> niceTicks(double lo, double hi, int target, double* step_out) {
  std::vector<double> ticks;
  if (step_out != nullptr) *step_out = 0;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || !(hi > lo) || target < 1) return ticks;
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

std::string tickLabel(double value, double step) {
  int decimals = 0;
  if (step > 0 && std::isfinite(step)) decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";  // no "-0.00"
  return s;
}

}  // namespace ccsim::render
