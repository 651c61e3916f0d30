// Slow (label "slow"): the paper's panel itself (Table II, f1 ≈ 0.0428 Hz, a 23 s period) cantilevered
// on a very heavy base, against Euler–Bernoulli over three periods (70 s simulated per case).
#include <gtest/gtest.h>

#include <cmath>

#include "panel_support.hpp"

using namespace ccsim;

TEST(PanelSlow, PaperPanelFrequencyMatchesEulerBernoulli) {
  for (const int bays : {10, 20}) {
    const auto s = plant::test::panelScenario({{"system.panel.bays=" + std::to_string(bays)}}, true);
    const double f1 = plant::test::eulerBernoulliF1(s.system.panel);
    EXPECT_NEAR(f1, 0.0428, 0.0001);
    const auto osc = plant::test::measurePanel(s, 3.2 / f1);
    ASSERT_GE(osc.crossings, 6);
    const double rel = 1.0 / (osc.period_s * f1) - 1.0;
    EXPECT_NEAR(rel, 0.0, 0.01) << "bays = " << bays;
    std::printf("paper panel, N = %d: f = %.6f Hz, Euler-Bernoulli %.6f Hz, rel %+.3e\n", bays, 1.0 / osc.period_s, f1,
                rel);
    RecordProperty("rel_error_N" + std::to_string(bays), std::to_string(rel));
  }
}
