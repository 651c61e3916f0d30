// The spatial plant over a minute of torque-free motion (scenarios/spatial/torque_free.yaml: the 7-joint chaser
// tumbling with its wheels and joints moving, and a free tumbling target): the momentum's drift against the step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "spatial_support.hpp"

using namespace ccsim;

namespace {

// The largest |P(t) − P(0)| / scale and |L(t) − L(0)| / scale over 60 s (sampled every 10 ms), the larger of the two;
// the scales are the sums of the bodies' momentum magnitudes (SpatialPlantState), as summary.json's max_rel_drift.
double drift60(double step_s) {
  plant::SpatialDescription d = plant::describeSpatial(test::repoScenario("scenarios/spatial/torque_free.yaml"));
  d.step_s = step_s;
  plant::SpatialPlant p(d);
  const auto s0 = p.state();
  const long n = std::lround(60.0 / step_s), every = std::max(1L, std::lround(0.01 / step_s));
  double worst = 0;
  for (long k = 1; k <= n; ++k) {
    p.step();
    if (k % every != 0) continue;
    const auto s = p.state();
    for (int a = 0; a < 3; ++a) {
      worst = std::max(worst, std::fabs(s.momentum_Ns[a] - s0.momentum_Ns[a]) / s0.momentum_scale_Ns);
      worst = std::max(worst, std::fabs(s.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]) /
                                  s0.angular_momentum_scale_Nms);
    }
  }
  return worst;
}

}  // namespace

// Bullet integrates semi-implicitly (first order): the drift is C dt. Measured over 60 s (sampled every 10 ms): 6.3e-5
// at the scenario's 1 ms, 3.2e-5 at 0.5 ms, 1.6e-5 at 0.25 ms (order 1.00), so 1e-6 takes a step under
// 1e-3 / 63 ≈ 1.6e-5 s (at 1.6e-5 it measured 1.015e-6); at 1e-5 s (simulation.step_s, the option that reaches it; 100×
// the default's cost) the law predicts 6.3e-7 and it measures 6.3e-7. The order is asserted within ±0.15 of 1; the
// last point against 1e-6.
TEST(SpatialPlantSlow, TorqueFreeMomentumDriftOverAMinuteIsFirstOrderInTheStep) {
  const double d1 = drift60(1e-3), d2 = drift60(5e-4), d4 = drift60(2.5e-4), fine = drift60(1e-5);
  std::printf("momentum drift over 60 s: %.3e at 1 ms, %.3e at 0.5 ms, %.3e at 0.25 ms, %.3e at 10 us\n", d1, d2, d4,
              fine);
  EXPECT_NEAR(std::log2(d1 / d2), 1.0, 0.15);
  EXPECT_NEAR(std::log2(d2 / d4), 1.0, 0.15);
  EXPECT_LT(fine, 1e-6);
  RecordProperty("rel_drift_60s_dt1e-3", std::to_string(d1));
  RecordProperty("rel_drift_60s_dt1e-5", std::to_string(fine));
}
