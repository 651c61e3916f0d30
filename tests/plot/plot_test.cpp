// engine/plot: the tick rule every figure uses, and the text of SVG documents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "ccsim/plot/plot.hpp"
#include "ccsim/plot/svg_text.hpp"

namespace ccsim::plot {
namespace {

TEST(PlotTicks, AreNiceAndCoverTheRange) {
  EXPECT_EQ(niceTicks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(-0.3, 0.3, 3), (std::vector<double>{-0.2, 0.0, 0.2}));
  const auto t = niceTicks(0.013, 0.087, 4);
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t[1] - t[0], 0.02, 1e-12);
  EXPECT_TRUE(niceTicks(1, 1, 5).empty());
  EXPECT_TRUE(niceTicks(NAN, 1, 5).empty());
}

// Every range gets two labelled ticks at least, inside it, a whole step apart: a live panel of a ±0.43° curve at its
// smallest height (target 2) drew a lone "0" at step 0.5.
TEST(PlotTicks, EveryRangeHasTwoTicksAtLeast) {
  EXPECT_EQ(niceTicks(-0.43, 0.43, 2).size() >= 2, true);
  std::uint64_t x = 88172645463325252ull;  // xorshift64: reproducible ranges over 12 decades
  for (int i = 0; i < 20000; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    const double u = static_cast<double>(x % 1000000) / 1e6, v = static_cast<double>((x >> 20) % 1000000) / 1e6;
    const double lo = (u - 0.5) * std::pow(10.0, -6 + static_cast<int>(x % 12));
    const double hi = lo + (0.001 + v) * std::pow(10.0, -6 + static_cast<int>((x >> 8) % 12));
    const int target = 1 + static_cast<int>((x >> 40) % 10);
    double step = 0;
    const auto t = niceTicks(lo, hi, target, &step);
    ASSERT_GE(t.size(), 2u) << lo << " " << hi << " target " << target;
    // A tick is k·step rounded once (half an ulp of its magnitude), or snapped to 0 within 1e-9 step; the range test
    // itself allows 1e-9 step beyond either end.
    const double ulp = 2.2e-16 * std::max(std::fabs(t[0]), std::fabs(t[1]));
    const double eps = 1e-9 * step + ulp;
    EXPECT_GE(t.front(), lo - eps);
    EXPECT_LE(t.back(), hi + eps);
    EXPECT_NEAR(t[1] - t[0], step, 1e-9 * step + 2 * ulp);
  }
}

TEST(PlotTicks, LabelsUseTheStepsPrecision) {
  EXPECT_EQ(tickLabel(0.05, 0.05), "0.05");
  EXPECT_EQ(tickLabel(1.5, 0.5), "1.5");
  EXPECT_EQ(tickLabel(200, 100), "200");
  EXPECT_EQ(tickLabel(-1e-17, 0.1), "0");
}

// Markup in a title or label cannot break the document: each of & < > " is escaped, everything else passes.
TEST(SvgText, EscapesMarkupAndKeepsTheRest) {
  EXPECT_EQ(svgEscape("a<b & \"c\">d"), "a&lt;b &amp; &quot;c&quot;&gt;d");
  EXPECT_EQ(svgEscape("F (N) · θ°"), "F (N) · θ°");
}

// Coordinates to 0.01 px, fixed: the same figure gives the same bytes.
TEST(SvgText, NumbersHaveTwoDecimals) {
  EXPECT_EQ(svgNumber(12.5), "12.50");
  EXPECT_EQ(svgNumber(-1.0 / 3), "-0.33");
  EXPECT_EQ(svgNumber(640), "640.00");
}

}  // namespace
}  // namespace ccsim::plot
