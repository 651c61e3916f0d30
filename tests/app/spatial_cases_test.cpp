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
// excited only by the base's motion, moves: its tip deflects by more than a millimetre flatwise (measured 1.1 cm) and
// twists, the EE touches the target.
TEST(SpatialCases, CccNonIdealInThreeDConservesMomentumThroughThePanel) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "spatial", "contact_ccc_nonideal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(ccsim::test::summaryNumber(r.summary, "momentum", "max_rel_drift"), 1e-4);
  EXPECT_GT(ccsim::test::summaryNumber(r.summary, "contact", "peak_force_N"), 0.0);
  auto columns = ccsim::test::telemetryColumns(r.telemetry);
  double flatwise = 0, twist = 0;
  for (const double v : columns["panel_tip_deflection_m"]) flatwise = std::max(flatwise, std::fabs(v));
  for (const double v : columns["panel_tip_twist_rad"]) twist = std::max(twist, std::fabs(v));
  std::printf("contact_ccc_nonideal: momentum drift %.2e of its scale, panel tip %.3e m flatwise, %.3e rad twist\n",
              ccsim::test::summaryNumber(r.summary, "momentum", "max_rel_drift"), flatwise, twist);
  EXPECT_GT(flatwise, 1e-3);
  EXPECT_GT(twist, 0.0);
}
