// The paper's four cases, run end to end (slow suite): what ccsim measures, asserted against the
// analysis in docs/results.md and docs/control.md, not against hoped-for numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ccsim/scenario/tree.hpp"
#include "case_run.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::readFile;
using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;

namespace {

using ccsim::test::CaseRun;

CaseRun run(const TempDir& dir, const std::string& name, const std::string& extra = "") {
  return ccsim::test::runCase(dir, "paper", name, extra);
}

double number(const ccsim::scenario::Node& root, const std::string& section, const std::string& key) {
  return ccsim::test::summaryNumber(root, section, key);
}

// The values of one telemetry column.
std::vector<double> column(const std::string& csv, const std::string& name) {
  return ccsim::test::telemetryColumns(csv)[name];
}

}  // namespace

TEST(PaperCases, CccAsWrittenLosesAFreeTargetAfterHalfARelativePeriod) {
  // docs/results.md: with x_e,d^c = x_t but no target acceleration, the EE–target relative loop is
  // m_d δ̈ + (K_d + b_e(1 + m_d/m_t)) δ̇ + (K_p + k_e(1 + m_d/m_t)) δ = f_d: ω' = 244.8 rad/s, ζ' = 0.043, so the
  // first touch rebounds and separates after about π/ω_d = 12.8 ms. At a 10 kHz control rate (so that the
  // 1 kHz hold does not blur it) the contact must last that long within 5 % (first-contact step 0.8 %, the
  // hold at 1e-4 s and the arm's own dynamics the rest).
  TempDir dir;
  const CaseRun r = run(dir, "fig5a_ccc_ideal",
                    "--set controller.manipulator_rate_hz=10000 --set controller.spacecraft_rate_hz=10000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double md = 2 * 1e6 / (7.5 * 7.5), ratio = 1 + md / 16.7;
  const double w = std::sqrt((1e6 + 1e6 * ratio) / md);
  const double zeta = (2 * 7.5 * md - 100 + 100 * ratio) / (2 * std::sqrt((1e6 + 1e6 * ratio) * md));
  const double half_period = M_PI / (w * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(number(r.summary, "contact", "duration_s"), half_period, 0.05 * half_period);
  EXPECT_GE(number(r.summary, "contact", "losses"), 1.0);
}

TEST(PaperCases, CccWithTheTargetAccelerationHoldsContactThroughTheCaptureWindow) {
  TempDir dir;
  const CaseRun r = run(dir, "../variants/ccc_ideal_target_accel");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.summary.find("contact")->find("held_capture_window")->scalar, "true");
  EXPECT_EQ(number(r.summary, "contact", "losses"), 0.0);
  EXPECT_LT(number(r.summary, "attitude", "max_error_deg"), 0.01);  // the paper's ideal attitude claim
  EXPECT_LT(number(r.summary, "ee", "max_free_error_m"), 1e-3);
}

// docs/results.md: under the non-ideal conditions the law with the target acceleration is broken by the eq. 77
// joint/wheel rate noise, not by the quantisation of the angles. With the paper's 0.003 rad encoders but the rate
// noise 100x smaller (ΔT = 5 s; the noise model has no lag) contact holds through the capture window; with the
// rate noise as written but the angles quantised 30000x finer (and the cameras' noise kept as written) it diverges.
TEST(PaperCases, NonIdealTargetAccelerationIsBrokenByTheRateNoiseNotTheQuantisation) {
  TempDir dir;
  const CaseRun quiet_rates = run(dir, "../variants/ccc_nonideal_target_accel",
                                  "--set sensors.velocity_difference_period_s=5");
  ASSERT_EQ(quiet_rates.exit_code, 0) << quiet_rates.err;
  EXPECT_EQ(quiet_rates.summary.find("contact")->find("held_capture_window")->scalar, "true");
  EXPECT_EQ(number(quiet_rates.summary, "contact", "losses"), 0.0);
  const CaseRun fine_angles = run(dir, "../variants/ccc_nonideal_target_accel",
                                  "--set sensors.encoder_resolution_rad=1e-7 "
                                  "--set sensors.velocity_difference_period_s=1.66667e-6 "
                                  "--set sensors.camera_position_sigma_m=5e-10 "
                                  "--set sensors.camera_angle_sigma_rad=7.0711e-9");
  EXPECT_EQ(fine_angles.exit_code, 1);
  EXPECT_NE(fine_angles.err.find("simulation diverged at t = 10.0"), std::string::npos) << fine_angles.err;
}

// The plant's conservation check: over a 30 s ideal run (approach, the touch, the rebound, 20 s of drift) the total
// momentum of chaser and target (their only external forces are none) stays within 1e-4 of its scale. Measured
// 2.5e-5: Bullet's generalized-coordinate integration under internal torques drifts O(dt) (docs/plant.md).
TEST(PaperCases, IdealThirtySecondRunConservesMomentum) {
  TempDir dir;
  const CaseRun r = run(dir, "fig5a_ccc_ideal", "--set simulation.duration_s=30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(r.summary, "timing", "sim_duration_s"), 30.0);
  EXPECT_LT(number(r.summary, "momentum", "max_rel_drift"), 1e-4);
  EXPECT_GT(number(r.summary, "contact", "peak_force_N"), 0.0);  // the run includes the impact
}

// docs/results.md: the relative loop against a free body of mass m_t, m_d δ̈ + K_d δ̇ + K_p δ = f_d − F − m_d ẍ_t with
// ẍ_t = F/m_t, settles (when contact holds) to F = f_d k_e / (K_p + k_e + k_e m_d/m_t) = f_d / (2 + m_d/m_t) with
// K_p = k_e; with the target acceleration added (from_force) the m_d/m_t term cancels: f_d / 2. Checked on the
// Bullet plant against a 1e6 kg body with a 1000x heavier base (so that neither recedes before the loop settles)
// and the loop at every plant step (10 kHz: at the paper's 1 kHz the 1 ms hold slows the settling to seconds).
// m_d = 35 556 kg is the paper's design (tests/control). Tolerance 0.2 %: the loop's 7.5 rad/s transient has
// decayed to ~1e-9 three seconds after the touch; measured 1.6e-6 (as written) and 1.4e-6 (from_force).
TEST(PaperCases, CccAgainstAHeavyFreeBodySettlesToTheDerivedForce) {
  TempDir dir;
  const std::string wall =
      "--set controller.manipulator_rate_hz=10000 --set simulation.duration_s=14 --set system.target.mass_kg=1e6 "
      "--set system.target.inertia_kgm2=1e6 --set system.base.mass_kg=19700 --set system.base.inertia_kgm2=1000";
  constexpr double kFd = 1.0, kMd = 35556.0, kMt = 1e6;
  const CaseRun as_written = run(dir, "fig5a_ccc_ideal", wall);
  ASSERT_EQ(as_written.exit_code, 0) << as_written.err;
  EXPECT_EQ(number(as_written.summary, "contact", "losses"), 0.0);
  const double predicted = kFd / (2.0 + kMd / kMt);  // 0.491266 N
  EXPECT_NEAR(number(as_written.summary, "contact", "final_force_N"), predicted, 2e-3 * predicted);
  const CaseRun with_accel = run(dir, "../variants/ccc_ideal_target_accel", wall);
  ASSERT_EQ(with_accel.exit_code, 0) << with_accel.err;
  EXPECT_EQ(number(with_accel.summary, "contact", "losses"), 0.0);
  EXPECT_NEAR(number(with_accel.summary, "contact", "final_force_N"), kFd / 2, 2e-3 * kFd / 2);
}

TEST(PaperCases, MbpdAndImpedanceLoseContact) {
  // The paper's Fig. 4: unsatisfactory contact with both baselines; ccsim measures a loss for each.
  TempDir dir;
  for (const char* name : {"fig4a_mbpd", "fig4b_impedance"}) {
    const CaseRun r = run(dir, name);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_GE(number(r.summary, "contact", "losses"), 1.0) << name;
    EXPECT_GT(number(r.summary, "contact", "peak_force_N"), 0.0) << name;
  }
}

TEST(PaperCases, NoisyForceDoesNotSwitchToContactGainsInFreeSpace) {
  // paper-notes point 7: with the F/T noise and the 5σ threshold the law stays in free space until the touch;
  // with the threshold at 0 (the literal law) noise alone switches it to contact during the approach.
  TempDir dir;
  const CaseRun with = run(dir, "fig5b_ccc_nonideal", "--set simulation.duration_s=8");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  for (double p : column(with.telemetry, "phase")) ASSERT_EQ(p, 0.0);
  const CaseRun literal = run(dir, "fig5b_ccc_nonideal",
                          "--set simulation.duration_s=1 --set controller.ccc.contact_threshold_N=0");
  ASSERT_EQ(literal.exit_code, 0) << literal.err;
  const auto phase = column(literal.telemetry, "phase");
  double switched = 0;
  for (double p : phase) switched += p;
  EXPECT_GT(switched, 0.9 * static_cast<double>(phase.size()));
}

TEST(PaperCases, NonIdealRunIsDeterministic) {
  TempDir dir;
  const CaseRun a = run(dir, "fig5b_ccc_nonideal", "--set simulation.duration_s=10.5");
  const CaseRun b = run(dir, "fig5b_ccc_nonideal", "--set simulation.duration_s=10.5 ");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.telemetry, b.telemetry);
}
