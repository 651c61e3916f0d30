// The spatial cases run whole (slow suite): scenarios/spatial/contact_ccc_nonideal.yaml, the paper's CCC under Fig. 5(b)'s
// non-ideal conditions in 3-D (the panel as the spatial truss, the slosh, noise, the 10 Hz spacecraft loop, the model
// errors), end to end through the real executable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "case_run.hpp"
#include "test_support.hpp"

using ccsim::test::TempDir;

// The whole 14 s: the system's momentum (every body, every panel node, the slosh mass) holds within 1e-4 of its scale
// through the approach and the touch — the contact's forces are internal, the law's torques too, and the panel's
// anchors drift second order in the 0.1 ms step (docs/plant.md, "The panel in 3-D"; measured 2.6e-6) — and the panel,
// excited only by the base's motion, moves all three ways, each to more than a fifth of what was measured (flatwise
// 1.1 cm, edgewise 0.24 mm, twist 6.9 mrad; a panel the base did not drive would stay at 0), and the EE touches the
// target.
TEST(SpatialCases, CccNonIdealInThreeDConservesMomentumThroughThePanel) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "spatial", "contact_ccc_nonideal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(ccsim::test::summaryNumber(r.summary, "momentum", "max_rel_drift"), 1e-4);
  EXPECT_GT(ccsim::test::summaryNumber(r.summary, "contact", "peak_force_N"), 0.0);
  auto columns = ccsim::test::telemetryColumns(r.telemetry);
  auto peak = [&](const char* column) {
    double p = 0;
    for (const double v : columns[column]) p = std::max(p, std::fabs(v));
    return p;
  };
  const double flatwise = peak("panel_tip_deflection_m"), edgewise = peak("panel_tip_edgewise_m");
  const double twist = peak("panel_tip_twist_rad");
  std::printf("contact_ccc_nonideal: momentum drift %.2e of its scale, panel tip %.3e m flatwise, %.3e m edgewise, "
              "%.3e rad twist\n", ccsim::test::summaryNumber(r.summary, "momentum", "max_rel_drift"), flatwise,
              edgewise, twist);
  EXPECT_GT(flatwise, 2e-3);
  EXPECT_GT(edgewise, 5e-5);
  EXPECT_GT(twist, 1.4e-3);
}
