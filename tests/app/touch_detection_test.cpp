// Touch detection from the sensor model end to end (slow suite): ccc_robust's contact threshold
// defaults to controller.ccc_robust.contact_threshold_sigmas (5) × sensors.force_sigma_N (docs/control.md,
// "Supervisor"), so a noisier F/T sensor raises it. robust_nonideal with the F/T noise five times Table III's
// (σ_F = 0.0385 N, the threshold then 0.1925 N) must still capture under the capture acceptance: no contact
// loss from the first touch to the grasp and the peak force within 3 f_d (f_d = 1 N: the law's steady force,
// docs/control.md). The same run with the threshold pinned at a fixed 0.0385 N (1σ of this noise) is the
// contrast: there the noise alone is read as contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "case_run.hpp"
#include "test_support.hpp"

using ccsim::test::TempDir;

namespace {

constexpr const char* kNoisier = "--set sensors.force_sigma_N=0.0385";

double number(const ccsim::scenario::Node& root, const std::string& section, const std::string& k) {
  return ccsim::test::summaryNumber(root, section, k);
}
bool flag(const ccsim::scenario::Node& root, const std::string& section, const std::string& k) {
  return ccsim::test::summaryFlag(root, section, k);
}

}  // namespace

TEST(TouchDetection, FiveTimesTheForceNoiseStillCapturesWithoutALossWithinThreeDesiredForces) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "capture", "robust_nonideal", kNoisier);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double peak = number(r.summary, "contact", "peak_force_N"), losses = number(r.summary, "contact", "losses");
  std::cout << "sigma_F = 0.0385 N, default threshold: grasped " << flag(r.summary, "capture", "grasped")
            << ", losses " << losses << ", peak " << peak << " N, contact before the grasp "
            << number(r.summary, "capture", "contact_before_grasp_s") << " s, attitude error "
            << number(r.summary, "attitude", "max_error_deg") << " deg\n";
  EXPECT_TRUE(flag(r.summary, "capture", "grasped"));
  EXPECT_EQ(losses, 0.0);  // from the first touch to the grasp
  EXPECT_LE(peak, 3.0 * 1.0);
  // The grasp follows the capture window (0.5 s) and the closing (0.2 s) from the first touch, give or take the
  // 1 ms loop and the detection (as tests/app/capture_cases_test.cpp): the touch is not detected late nor early.
  EXPECT_NEAR(number(r.summary, "capture", "contact_before_grasp_s"), 0.7, 0.01);
}

// The contrast: the same noise with the threshold pinned at the old fixed 0.0385 N, 1σ of this noise (|F| of the
// two-axis noise exceeds 1σ in e^(−1/2) = 61 % of the samples, Rayleigh). The EE's 5 mm gap check then passes on the
// final approach's last millimetres and the capture window opens on noise before the EE touches the face, so the
// close command comes less than the 0.7 s of window and closing after the first true touch. (Measured at the time of
// writing: 0.375 s, and a 36 N peak.) This is what the default above prevents.
TEST(TouchDetection, TheOldFixedThresholdUnderFiveTimesTheNoiseOpensTheWindowBeforeTheTouch) {
  TempDir dir;
  const auto r = ccsim::test::runCase(dir, "capture", "robust_nonideal",
                                      std::string(kNoisier) + " --set controller.ccc_robust.contact_threshold_N=0.0385");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double before_grasp = number(r.summary, "capture", "contact_before_grasp_s");
  std::cout << "sigma_F = 0.0385 N, threshold 0.0385 N: grasped " << flag(r.summary, "capture", "grasped")
            << ", losses " << number(r.summary, "contact", "losses") << ", peak "
            << number(r.summary, "contact", "peak_force_N") << " N, contact before the grasp " << before_grasp << " s\n";
  ASSERT_TRUE(std::isfinite(before_grasp));
  EXPECT_LT(before_grasp, 0.7 - 0.01);
}
