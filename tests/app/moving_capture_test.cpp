// The capture of a moving target end to end (slow suite): scenarios/capture/moving_nonideal.yaml (fig5b's conditions,
// 2 mm/s towards the chaser, 2 deg/s) through the rendezvous and the supervisor, and a target beyond the envelope
// that must end in a named outcome with exit 0, never a divergence (docs/control.md, "Supervisor").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "case_run.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::TempDir;

namespace {

std::string text(const ccsim::scenario::Node& root, const std::string& section, const std::string& k) {
  return ccsim::test::summaryText(root, section, k);
}

}  // namespace

// The acceptance of moving_nonideal (docs/results.md, "A moving target"): no loss before the grasp, the peak within
// 3 f_d (f_d = 1 N), the grasp 0.7 s after the touch (the 0.5 s window and the 0.2 s closing), in one attempt with no
// fault, the attitude error within fig5b's 0.82 deg; after the grasp the target settles on the EE, the brakes engage
// and the locked stack's attitude rate settles, each within the run (their times are not null).
TEST(MovingCapture, MovingNonidealIsCapturedThroughTheStandOffWithoutALoss) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "capture", "moving_nonideal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(text(r.summary, "capture", "outcome"), "captured");
  EXPECT_EQ(ccsim::test::summaryNumber(r.summary, "capture", "attempts"), 1.0);
  EXPECT_EQ(ccsim::test::summaryNumber(r.summary, "capture", "faults"), 0.0);
  EXPECT_EQ(ccsim::test::summaryNumber(r.summary, "contact", "losses"), 0.0);
  EXPECT_LE(ccsim::test::summaryNumber(r.summary, "contact", "peak_force_N"), 3.0);
  EXPECT_NEAR(ccsim::test::summaryNumber(r.summary, "capture", "contact_before_grasp_s"), 0.7, 0.01);
  EXPECT_LE(ccsim::test::summaryNumber(r.summary, "attitude", "max_error_deg"), 0.82);
  for (const char* k : {"settled_time_s", "rigidised_time_s", "detumbled_time_s"})
    EXPECT_TRUE(std::isfinite(ccsim::test::summaryNumber(r.summary, "capture", k))) << k;
  // The brakes only once the target rests on the EE: after it settled (rigidise_s = 0.5 s of the same band).
  EXPECT_GE(ccsim::test::summaryNumber(r.summary, "capture", "rigidised_time_s"),
            ccsim::test::summaryNumber(r.summary, "capture", "settled_time_s"));
  const std::string events = text(r.summary, "capture", "transitions");
  EXPECT_NE(events.find("stand-off (on the stand-off)"), std::string::npos) << events;
  EXPECT_NE(events.find("final approach (settled on the stand-off)"), std::string::npos) << events;
}

// The approach is sized by the wheel (scenarios/variants/moving_turning_away.yaml, run 61 of the campaign: drifting
// away at 1.6 mm/s while turning 2.9 deg/s).
// The fixture leaves the arm's reach ~11 s in, so the 10 s approach arrives too late and the law shortens it, but
// only while holding the attitude keeps the wheel within wheel_authority (0.8) of its 0.1 N m limit. The predicted
// peak must stay within that share, and must agree with the torque the wheel actually gave during the approach (the
// telemetry's phase 0) to within the 20 % the authority leaves for what the prediction omits: the attitude's
// feedback, the velocity terms and the arm's change of configuration along the approach. The wheel is never
// saturated, and the capture meets the campaign's criteria.
TEST(MovingCapture, TheWheelSizesAShortenedApproachAndItsPredictionHolds) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "variants", "moving_turning_away");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double T = ccsim::test::summaryNumber(r.summary, "capture", "approach_duration_s");
  EXPECT_LT(T, 10.0);
  EXPECT_GE(T, 5.0);
  const double predicted = ccsim::test::summaryNumber(r.summary, "capture", "approach_wheel_torque_Nm");
  EXPECT_LE(predicted, 0.8 * 0.1 + 1e-12);
  const auto cols = ccsim::test::telemetryColumns(r.telemetry);
  double measured = 0;
  for (std::size_t i = 0; i < cols.at("phase").size(); ++i)
    if (cols.at("phase")[i] == 0 && cols.at("t_s")[i] > 0.5) measured = std::max(measured, std::fabs(cols.at("tau_rw1_Nm")[i]));
  EXPECT_NEAR(measured, predicted, 0.2 * predicted);
  const auto* sat = r.summary.find("actuators") ? r.summary.find("actuators")->find("saturated_ticks") : nullptr;
  ASSERT_NE(sat, nullptr);
  ASSERT_NE(sat->find("rw1_torque"), nullptr);
  EXPECT_EQ(sat->find("rw1_torque")->scalar, "0");
  EXPECT_EQ(text(r.summary, "capture", "outcome"), "captured");
  EXPECT_EQ(ccsim::test::summaryNumber(r.summary, "contact", "losses"), 0.0);
  EXPECT_LE(ccsim::test::summaryNumber(r.summary, "contact", "peak_force_N"), 3.0);
  EXPECT_LE(ccsim::test::summaryNumber(r.summary, "attitude", "max_error_deg"), 0.82);
}

// 10 deg/s: the fixture is out of the arm's reach for most of each turn. The run must end with a named outcome that
// is not a capture, and exit 0.
TEST(MovingCapture, ATargetTurningTenDegreesASecondEndsInANamedOutcomeNotADivergence) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "capture", "moving_nonideal",
                                      "--set system.target.angular_velocity_dps=10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string outcome = text(r.summary, "capture", "outcome");
  EXPECT_TRUE(outcome == "missed" || outcome == "aborted") << outcome;
  EXPECT_FALSE(text(r.summary, "capture", "reason").empty());
}

// The path mode (robust_nonideal: a target at rest) against a target turning 3 deg/s: the face's corner strikes the EE
// during the path (40 N) and the law, which has no rendezvous, asked for unbounded torques and diverged. Now its
// safety bound aborts to the safe hold: a named outcome, exit 0.
TEST(MovingCapture, ThePathModeAgainstATurningTargetAbortsInsteadOfDiverging) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "capture", "robust_nonideal", "--set system.target.angular_velocity_dps=3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(text(r.summary, "capture", "outcome"), "aborted");
  EXPECT_EQ(text(r.summary, "capture", "reason"), "a commanded torque or rate beyond its safety bound");
}
