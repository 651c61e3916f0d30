// Statistics: the Wilson interval against published values, percentiles, moments.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/campaign/stats.hpp"

namespace cc = ccsim::campaign;

// Newcombe (1998), "Two-sided confidence intervals for the single proportion: comparison of seven methods",
// Statistics in Medicine 17, 857-872, Table II, method 3 (Wilson score, no continuity correction), given to 4 places.
TEST(Stats, WilsonIntervalMatchesNewcombesTable) {
  struct Case {
    long r, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                        Case{1, 29, 0.0061, 0.1718}}) {
    const cc::Interval w = cc::wilson(c.r, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.r << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.r << "/" << c.n;
  }
  const cc::Interval all = cc::wilson(20, 20);  // the mirror of 0/20
  EXPECT_NEAR(all.lo, 1 - 0.1611, 5e-5);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  const cc::Interval none = cc::wilson(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(Stats, PercentilesInterpolateLinearly) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(cc::percentile(v, 50), 2.5);
  EXPECT_DOUBLE_EQ(cc::percentile(v, 25), 1.75);
  EXPECT_DOUBLE_EQ(cc::percentile(v, 0), 1);
  EXPECT_DOUBLE_EQ(cc::percentile(v, 100), 4);
  const cc::Summary s = cc::summarize({4, 1, 3, 2});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.p99, 3.97);
  EXPECT_DOUBLE_EQ(s.p1, 1.03);
}

TEST(Stats, CorrelationOfLinearDataIsOne) {
  EXPECT_NEAR(cc::correlation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-15);
  EXPECT_NEAR(cc::correlation({1, 2, 3}, {6, 4, 2}), -1.0, 1e-15);
  EXPECT_EQ(cc::correlation({1, 1, 1}, {1, 2, 3}), 0.0);
}
