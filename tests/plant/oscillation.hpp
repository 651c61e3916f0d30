#pragma once
// Measures a decaying oscillation from a sampled signal: period from zero crossings (linear
// interpolation), damping ratio from the logarithmic decrement of successive positive peaks
// (parabolic interpolation). Independent of the plant: only the samples.
#include <cmath>
#include <vector>

namespace ccsim::plant::test {

struct Oscillation {
  double period_s = 0;         // damped period
  double damping_ratio = 0;    // from the log decrement (0 when fewer than two peaks)
  int crossings = 0;
  double first_peak = 0, last_peak = 0;  // first and last positive peak (0 when none)
  double mean = 0;  // mean of x over whole periods (first crossing to the last one a whole period on): ~0 without drift
};

inline Oscillation measureOscillation(const std::vector<double>& x, double dt_s) {
  Oscillation out;
  std::vector<double> crossings, peaks;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if ((x[k - 1] < 0) != (x[k] < 0) && x[k - 1] != x[k])
      crossings.push_back((static_cast<double>(k - 1) + x[k - 1] / (x[k - 1] - x[k])) * dt_s);
    if (k + 1 < x.size() && x[k] > 0 && x[k] >= x[k - 1] && x[k] > x[k + 1]) {
      const double a = x[k - 1], b = x[k], c = x[k + 1];
      const double denom = a - 2 * b + c;
      peaks.push_back(denom != 0 ? b - (a - c) * (a - c) / (8 * denom) : b);
    }
  }
  out.crossings = static_cast<int>(crossings.size());
  if (!peaks.empty()) {
    out.first_peak = peaks.front();
    out.last_peak = peaks.back();
  }
  if (crossings.size() >= 3) {
    const std::size_t last = (crossings.size() - 1) / 2 * 2;  // an even number of half periods
    const auto k0 = static_cast<std::size_t>(std::ceil(crossings.front() / dt_s));
    const auto k1 = static_cast<std::size_t>(std::floor(crossings[last] / dt_s));
    double sum = 0;
    for (std::size_t k = k0; k <= k1 && k < x.size(); ++k) sum += x[k];
    if (k1 >= k0) out.mean = sum / static_cast<double>(k1 - k0 + 1);
  }
  if (crossings.size() >= 2)
    out.period_s = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  if (peaks.size() >= 2) {
    const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
    out.damping_ratio = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  }
  return out;
}

}  // namespace ccsim::plant::test
