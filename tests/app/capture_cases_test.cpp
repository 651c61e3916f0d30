// The capture cases end to end (slow suite): scenarios/capture/robust_{nonideal,ideal}.yaml, asserted against the
// acceptance of docs/results.md "Capture" and against the analysis behind each threshold, not hoped-for numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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
  return ccsim::test::runCase(dir, "capture", name, extra);
}
double number(const ccsim::scenario::Node& root, const std::string& section, const std::string& k) {
  return ccsim::test::summaryNumber(root, section, k);
}
bool flag(const ccsim::scenario::Node& root, const std::string& section, const std::string& k) {
  return ccsim::test::summaryFlag(root, section, k);
}
std::map<std::string, std::vector<double>> columns(const std::string& csv) { return ccsim::test::telemetryColumns(csv); }

// The capture acceptance (docs/results.md "Capture"), for one run of a capture scenario. f_d = 1 N is the law's
// steady force (K_p = 0 and the force integral: the wall force is f_d, docs/control.md); 0.82 deg is fig5b as written.
void expectCapture(const CaseRun& r, double max_attitude_deg) {
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(flag(r.summary, "capture", "grasped"));
  EXPECT_EQ(number(r.summary, "contact", "losses"), 0.0);  // from the first touch to the grasp
  // The grasp follows the capture window (0.5 s) and the closing (0.2 s) from the first touch, give or take the
  // 1 ms loop and the contact detection.
  EXPECT_NEAR(number(r.summary, "capture", "contact_before_grasp_s"), 0.7, 0.01);
  EXPECT_LE(number(r.summary, "contact", "peak_force_N"), 3.0 * 1.0);
  EXPECT_LE(number(r.summary, "attitude", "max_error_deg"), max_attitude_deg);
  // After the grasp the target comes to rest relative to the base: over the run's last 2 s its speed and rate
  // relative to the base are below the settling bands (1 mm/s, 0.1 deg/s) in rms, and at the end. (Not every sample:
  // under fig5b's panel the speed rises above 1 mm/s in a few percent of them to the end, docs/results.md.)
  EXPECT_LT(number(r.summary, "capture", "relative_speed_rms_mps"), 1e-3);
  EXPECT_LT(number(r.summary, "capture", "relative_rate_rms_dps"), 0.1);
  EXPECT_LT(number(r.summary, "capture", "final_relative_speed_mps"), 1e-3);
  EXPECT_LT(number(r.summary, "capture", "final_relative_rate_dps"), 0.1);
}

}  // namespace

// One run shared by the tests that read it.
class RobustNonideal : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    run_ = new CaseRun(run(*dir_, "robust_nonideal"));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static TempDir* dir_;
  static CaseRun* run_;
};
TempDir* RobustNonideal::dir_ = nullptr;
CaseRun* RobustNonideal::run_ = nullptr;

TEST_F(RobustNonideal, CapturesWithoutALossAndStabilisesTheStack) { expectCapture(*run_, 0.82); }

// The estimator's joint rates against the plant's truth, and eq. 77's rates (the fig5b sensors' noise model) against
// the same truth, over the run up to the grasp (free space, approach, contact): the estimator's rms error must be
// >= 10x lower. Measured (docs/estimation.md): 62x, 36x, 17x for joints 1-3 over that window (69x, 56x, 18x in free
// space, 33x, 11x, 17x in contact).
TEST_F(RobustNonideal, EstimatedJointRatesAreTenTimesCloserToTheTruthThanEq77) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  auto c = columns(run_->telemetry);
  const double t_grasp = number(run_->summary, "capture", "grasp_time_s");
  ASSERT_TRUE(std::isfinite(t_grasp));
  for (int j = 1; j <= 3; ++j) {
    const auto& truth = c["qdot" + std::to_string(j) + "_radps"];
    const auto& est = c["qdot" + std::to_string(j) + "_estimated_radps"];
    const auto& meas = c["qdot" + std::to_string(j) + "_measured_radps"];
    const auto& t = c["t_s"];
    ASSERT_FALSE(truth.empty());
    double se = 0, sm = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < 1.0 || t[i] > t_grasp) continue;  // the first second: the filters converge from eq. 77's start
      se += (est[i] - truth[i]) * (est[i] - truth[i]);
      sm += (meas[i] - truth[i]) * (meas[i] - truth[i]);
    }
    EXPECT_GE(std::sqrt(sm / se), 10.0) << "joint " << j;
  }
}

TEST(CaptureCases, RobustIdealCapturesWithoutALoss) {
  TempDir dir;
  const CaseRun r = run(dir, "robust_ideal");
  expectCapture(r, 0.01);  // the paper's ideal attitude claim
  // Without panel, slosh and noise the target settles in its bands (metrics.capture: 1 mm/s, 0.1 deg/s, held 2 s)
  // within the stabilisation's transient: the EE PD at omega_n = 2 rad/s, zeta = 1 decays as (1 + w t) e^(-w t), to 2 %
  // in 5.8 / w = 2.9 s (measured: 2.017 s after the grasp). The base's rate stays within 0.01 deg/s throughout (the
  // paper's ideal attitude; measured: from the grasp on, 0 s).
  EXPECT_LT(number(r.summary, "capture", "settled_time_s"), 3.5);
  EXPECT_LT(number(r.summary, "capture", "detumbled_time_s"), 3.5);
  // No external force acts on chaser and target, through the grasp too: the momentum stays within the plant's
  // first-order drift (1e-4 of its scale over a 30 s run, PaperCases.IdealThirtySecondRunConservesMomentum).
  EXPECT_LT(number(r.summary, "momentum", "max_rel_drift"), 1e-4);
}

// Settling times do not depend on the run's length: robust_nonideal run for 20, 30 and 40 s has the same
// settling times within one control tick (1 ms), or none in a shorter run only where the hold (metrics.capture.hold_s)
// that a longer run found did not fit before the shorter one's end. The runs are identical up to the shorter one's
// end (same seed, same steps), so any other difference is the metric's. Measured (docs/results.md):
// capture.settled_time_s null, null, 20.523 s; capture.detumbled_time_s null in all three.
TEST(CaptureCases, SettlingTimesDoNotDependOnTheRunsLength) {
  TempDir dir;
  const double hold_s = 2.0;  // metrics.capture.hold_s's default
  struct Length {
    double duration_s;
    CaseRun run;
  };
  std::vector<Length> runs;
  for (double d : {20.0, 30.0, 40.0}) {
    runs.push_back({d, run(dir, "robust_nonideal", "--set simulation.duration_s=" + std::to_string(d))});
    ASSERT_EQ(runs.back().run.exit_code, 0) << runs.back().run.err;
  }
  const double grasp_s = number(runs[0].run.summary, "capture", "grasp_time_s");
  ASSERT_TRUE(std::isfinite(grasp_s));
  for (const char* key : {"settled_time_s", "detumbled_time_s"}) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      for (std::size_t j = i + 1; j < runs.size(); ++j) {
        SCOPED_TRACE(std::string(key) + ": " + std::to_string(runs[i].duration_s) + " s against " +
                     std::to_string(runs[j].duration_s) + " s");
        EXPECT_EQ(number(runs[j].run.summary, "capture", "grasp_time_s"), grasp_s);
        const double shorter = number(runs[i].run.summary, "capture", key);
        const double longer = number(runs[j].run.summary, "capture", key);
        if (std::isfinite(shorter)) {
          EXPECT_NEAR(longer, shorter, 1e-3 + 1e-9);
        } else if (std::isfinite(longer)) {  // the longer run's entry plus its hold lies past the shorter run's end
          EXPECT_GT(grasp_s + longer + hold_s, runs[i].duration_s - 1e-3);
        }
      }
    }
  }
  // Not vacuous: the longest run does find the stack settled (at 20.523 s, measured).
  EXPECT_TRUE(std::isfinite(number(runs.back().run.summary, "capture", "settled_time_s")));
}

// Robust to what the paper calls robustness: other noise seeds, the ±10 % model errors flipped in sign, and the
// target's mass 10 % off the controller's belief either way (scripts/capture-robustness.sh runs the full table).
TEST(CaptureCases, RobustNonidealCapturesForOtherSeedsAndFlippedErrors) {
  TempDir dir;
  for (const char* seed : {"2", "3"}) {
    SCOPED_TRACE(std::string("seed ") + seed);
    expectCapture(run(dir, "robust_nonideal", std::string("--set simulation.seed=") + seed), 0.82);
  }
  SCOPED_TRACE("flipped errors");
  expectCapture(run(dir, "robust_nonideal",
                    "--set conditions.uncertainty.base_mass_factor=0.9 --set conditions.uncertainty.base_inertia_factor=1.1 "
                    "--set 'conditions.uncertainty.base_com_offset_m=[0, -0.016]' "
                    "--set conditions.uncertainty.contact_stiffness_factor=0.9 "
                    "--set conditions.uncertainty.contact_damping_factor=1.1"),
                0.82);
}

TEST(CaptureCases, RobustNonidealCapturesWithTheTargetMassTenPercentOff) {
  TempDir dir;
  for (const char* factor : {"1.1", "0.9"}) {
    SCOPED_TRACE(std::string("believed / true target mass ") + factor);
    expectCapture(run(dir, "robust_nonideal", std::string("--set conditions.uncertainty.target_mass_factor=") + factor),
                  0.82);
  }
}

// Ablation (docs/results.md): under the fig5b noise, the same law fed eq. 77's rates instead of the estimator's still
// holds the contact (its normal loop damps the F/T's rate, not the encoders'), but after the grasp the stabilisation
// damps eq. 77's 0.0245 rad/s of joint-rate noise, ~1e-2 m/s at the target: it never comes to rest (measured: 1.3e-2
// m/s at the end; with the estimator 4-6e-4 m/s).
TEST(CaptureCases, WithoutTheEstimatorTheStackNeverComesToRest) {
  TempDir dir;
  const CaseRun r = run(dir, "robust_nonideal", "--set controller.estimator.type=none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(flag(r.summary, "capture", "grasped"));
  EXPECT_FALSE(std::isfinite(number(r.summary, "capture", "settled_time_s")));
  EXPECT_GT(number(r.summary, "capture", "relative_speed_rms_mps"), 5e-3);
  EXPECT_GT(number(r.summary, "capture", "final_relative_speed_mps"), 5e-3);
}

// Fig. 8 of a capture run has a fourth panel, (d) captured (docs/render.md): four frames side by side.
TEST(CaptureCases, FigEightOfACaptureHasACapturedPanel) {
  TempDir dir;
  const auto out = dir.path() / "film";
  const auto r = runCcsim("run '" + sourcePath("scenarios/capture/robust_ideal.yaml") + "' --quiet --out '" +
                          out.string() + "' --set render.width=320 --set render.height=180 --set render.fps=10 "
                          "--set outputs.video=false --set outputs.plots=false --set outputs.snapshot_every_frames=0 "
                          "--set 'outputs.snapshot_times_s=[]' --set 'render.panels=[]'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = readFile(out / "fig8.png");
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_GE(be32(16), 4u * 320u);  // IHDR width: four 320 px panels and their gutters
  EXPECT_LT(be32(16), 5u * 320u);
  EXPECT_EQ(be32(20), 180u);
}
