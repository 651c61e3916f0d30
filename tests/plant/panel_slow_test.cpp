// Slow (label "slow"): the paper's panel itself (Table II, f1 ≈ 0.0428 Hz, a 23 s period) cantilevered
// on a very heavy base, against Euler–Bernoulli over 3.2 periods (75 s simulated per case), and a 30 s run of the
// stiff panel on the floating base for the momentum totals. Both run well past the few seconds after which the
// truss, without the in-plane projection, buckles out of its plane and drifts (docs/plant.md).
#include <gtest/gtest.h>

#include <cmath>

#include "panel_support.hpp"

using namespace ccsim;

TEST(PanelSlow, PaperPanelFrequencyMatchesEulerBernoulli) {
  for (const int bays : {10, 20}) {
    const auto s = plant::test::panelScenario({{"system.panel.bays=" + std::to_string(bays)}}, true);
    EXPECT_NEAR(plant::test::eulerBernoulliF1(s.system.panel), 0.0428, 0.0001);
    const double rel = plant::test::expectEulerBernoulliFrequency(s, "paper panel, N = " + std::to_string(bays));
    RecordProperty("rel_error_N" + std::to_string(bays), std::to_string(rel));
  }
}

TEST(PanelSlow, FloatingBaseMomentumIsConstantOverThirtySeconds) {
  // Table I base floating and at rest, the stiff panel (E x 100, N = 20: unprojected, it leaves its plane after ~5 s)
  // swinging with 2 cm/s at the tip, so the panel's own momentum sets the scale (~1e-2 N s). The totals after the
  // one-step anchor jump stay within 1e-3 of that scale: what remains is a steady O(dt²) drift of the anchor
  // coupling, 1.4e-7 N s per second at dt = 1e-4 (x3.7 per doubling of dt), 4.2e-6 N s (4e-4) after 30 s, and a
  // jump of L of 1.1e-7 N m s (O(dt)) in the first periods. Out of plane the totals would drift by 1.9e-4 N s (1.8e-2).
  const auto s = plant::test::panelScenario({{"system.panel.youngs_modulus_Pa=15.0e8"}, {"system.panel.bays=20"}},
                                            false, 0.02);
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  p.step();
  const auto p1 = p.state().momentum_Ns;
  const double l1 = p.state().angular_momentum_z_Nms;
  const double scale_p = p.state().momentum_scale_Ns, scale_l = p.state().angular_momentum_scale_Nms;
  const double f1 = plant::test::eulerBernoulliF1(s.system.panel);
  std::vector<double> tip;
  double dp = 0, dl = 0, base_rate = 0;
  const long n = std::lround(30.0 / s.simulation.step_s);
  for (long k = 1; k < n; ++k) {
    p.step();
    const auto& st = p.state();
    dp = std::max(dp, std::hypot(st.momentum_Ns[0] - p1[0], st.momentum_Ns[1] - p1[1]));
    dl = std::max(dl, std::fabs(st.angular_momentum_z_Nms - l1));
    base_rate = std::max(base_rate, std::fabs(st.base_rate_radps));
    tip.push_back(st.panel_tip_deflection_m);
  }
  EXPECT_GT(base_rate, 1e-3) << "the base should react to the panel";
  std::printf("floating base + stiff panel over 30 s: |dP| %.3e N s (rel %.2e), |dL| %.3e N m s (rel %.2e)\n", dp,
              dp / scale_p, dl, dl / scale_l);
  EXPECT_LT(dp / scale_p, 1e-3);
  EXPECT_LT(dl / scale_l, 1e-4);
  // The coupled panel (stiffer than cantilevered: the light base moves) keeps oscillating about zero. Over its
  // 16 periods the peaks fall by 1.8 %, the implicit step's damping (ζ ≈ π f dt = 1.7e-4): 3 % allowed; the drift
  // this guards against took the tip from 6 mm to 4 cm.
  const auto osc = plant::test::measureOscillation(tip, s.simulation.step_s);
  EXPECT_GE(osc.crossings, static_cast<int>(2 * 30.0 * f1));
  plant::test::expectCleanOscillation(osc, 30.0 * f1, "floating base", 0.03);
  std::printf("floating base: f = %.5f Hz (cantilever %.5f Hz), %d crossings, mean %.1e m, peaks %.4e -> %.4e m\n",
              1.0 / osc.period_s, f1, osc.crossings, osc.mean, osc.first_peak, osc.last_peak);
  RecordProperty("dP_rel", std::to_string(dp / scale_p));
  RecordProperty("dL_rel", std::to_string(dl / scale_l));
}
