#pragma once
// Statistics of a campaign: the Wilson score interval of a success rate, and the moments and percentiles of a metric.
#include <vector>

namespace ccsim::campaign {

struct Interval {
  double lo = 0, hi = 0;
};

// Wilson score interval for `successes` of `n` trials at z (1.959963984540054 for 95 %). n = 0 gives [0, 1].
Interval wilson(long successes, long n, double z = 1.959963984540054);

struct Summary {
  long n = 0;
  double mean = 0, std = 0, min = 0, max = 0;  // std: sample standard deviation (n - 1); 0 for n < 2
  double p1 = 0, p5 = 0, p50 = 0, p95 = 0, p99 = 0;
};

// Percentile q in [0, 100] of sorted values, linear between order statistics (R's type 7, numpy's default).
double percentile(const std::vector<double>& sorted, double q);
Summary summarize(std::vector<double> values);

// Pearson correlation of x and y (0 when either is constant or n < 2).
double correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace ccsim::campaign
