#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/compare/tolerances.hpp"
#include "test_support.hpp"

namespace ccsim::compare {
namespace {

std::vector<std::string> errorsOf(const std::string& yaml, test::TempDir& dir) {
  const auto path = dir.write("tol.yaml", yaml);
  try {
    loadTolerances(path.string());
  } catch (const ToleranceError& e) {
    return e.messages();
  }
  return {};
}

TEST(Tolerances, DefaultsAreDocumentedValues) {
  const Tolerances t = defaultTolerances();
  const Tolerance x = t.telemetry.resolve("contact_force_N");
  EXPECT_EQ(x.abs, 1e-6);
  EXPECT_EQ(x.rel, 1e-6);
  EXPECT_EQ(x.source, "default");
  EXPECT_EQ(t.images.defaults.threshold, 12);
  EXPECT_EQ(t.images.defaults.max_fraction, 1e-4);
  EXPECT_EQ(t.images.defaults.min_psnr_db, 0.0);
  EXPECT_TRUE(t.summary.ignored("timing.wall_s"));
  EXPECT_TRUE(t.summary.ignored("timing.real_time_factor"));
  EXPECT_FALSE(t.summary.ignored("timing.steps")) << "the step count defines the run: compared";
}

TEST(Tolerances, AcceptsWithinMaxOfAbsoluteAndRelative) {
  const Tolerance t{1e-3, 1e-2, ""};
  EXPECT_TRUE(t.accepts(0.0, 1e-3));         // abs bound
  EXPECT_FALSE(t.accepts(0.0, 1.1e-3));
  EXPECT_TRUE(t.accepts(100.0, 101.0));      // rel: 1e-2 · 101 = 1.01 ≥ 1
  EXPECT_FALSE(t.accepts(100.0, 102.0));     // 2 > 1.02
  EXPECT_TRUE(t.accepts(101.0, 100.0)) << "symmetric in REF and NEW";
}

TEST(Tolerances, NanEqualsNanAndInfinityOnlyItself) {
  const Tolerance t{1e-9, 1e-6, ""};
  const double nan = std::nan(""), inf = HUGE_VAL;
  EXPECT_TRUE(t.accepts(nan, nan));
  EXPECT_TRUE(t.accepts(nan, -nan));
  EXPECT_FALSE(t.accepts(nan, 0.0));
  EXPECT_FALSE(t.accepts(1.0, nan));
  EXPECT_TRUE(t.accepts(inf, inf));
  EXPECT_FALSE(t.accepts(inf, -inf));
  EXPECT_FALSE(t.accepts(inf, 1e308));
}

TEST(Tolerances, ColumnBeatsPatternBeatsUnitBeatsDefaultFieldByField) {
  test::TempDir dir;
  const auto path = dir.write("tol.yaml", R"(
telemetry:
  default: {abs: 1.0e-9, rel: 1.0e-6}
  units: {_deg: {abs: 1.0e-6}, _m: {abs: 1.0e-5, rel: 1.0e-4}, _desired_m: {abs: 2.0e-5}}
  columns:
    q*_deg: {abs: 1.0e-3}
    q1_deg: {rel: 0.5}
    contact_force_N: {abs: 1.0e-3}
)");
  const Tolerances t = loadTolerances(path.string());
  const NumericTolerances& n = t.telemetry;
  // q1_deg: abs from the pattern (q*_deg beats the unit), rel from the exact name.
  Tolerance q1 = n.resolve("q1_deg");
  EXPECT_EQ(q1.abs, 1e-3);
  EXPECT_EQ(q1.rel, 0.5);
  EXPECT_EQ(q1.source, "abs columns.q*_deg, rel columns.q1_deg");
  // q2_deg: the pattern's abs, the default's rel.
  EXPECT_EQ(n.resolve("q2_deg").abs, 1e-3);
  EXPECT_EQ(n.resolve("q2_deg").rel, 1e-6);
  // A unit alone: base_angle_deg takes _deg's abs, the default's rel.
  EXPECT_EQ(n.resolve("base_angle_deg").abs, 1e-6);
  EXPECT_EQ(n.resolve("base_angle_deg").rel, 1e-6);
  // One unit entry applies, the longest matching suffix: _desired_m (abs only) over _m, so rel falls back to the
  // default, not to the shorter suffix.
  EXPECT_EQ(n.resolve("ee_x_desired_m").abs, 2e-5);
  EXPECT_EQ(n.resolve("ee_x_desired_m").rel, 1e-6);
  EXPECT_EQ(n.resolve("ee_x_m").abs, 1e-5);
  EXPECT_EQ(n.resolve("ee_x_m").rel, 1e-4);
  // Suffixes are whole: tau1_Nm is not an _m column, contact_force_N only its own entry.
  EXPECT_EQ(n.resolve("tau1_Nm").abs, 1e-9);
  EXPECT_EQ(n.resolve("contact_force_N").abs, 1e-3);
  EXPECT_EQ(n.resolve("contact_force_N").rel, 1e-6);
}

TEST(Tolerances, SummaryIgnoreAddsToTheWallClockKeys) {
  test::TempDir dir;
  const auto path = dir.write("tol.yaml", "summary:\n  ignore: [capture.*]\n  keys: {contact.peak_force_N: {abs: 0.5}}\n");
  const Tolerances t = loadTolerances(path.string());
  EXPECT_TRUE(t.summary.ignored("capture.grasp_time_s"));
  EXPECT_TRUE(t.summary.ignored("timing.wall_s"));
  EXPECT_FALSE(t.summary.ignored("contact.peak_force_N"));
  EXPECT_EQ(t.summary.resolve("contact.peak_force_N").abs, 0.5);
  EXPECT_EQ(t.summary.resolve("contact.peak_force_N").source, "abs keys.contact.peak_force_N, rel default");
}

TEST(Tolerances, ImageRulesOverrideTheDefaultsPerFile) {
  test::TempDir dir;
  const auto path = dir.write("tol.yaml", R"(
images:
  threshold: 20
  files:
    video.mp4: {max_fraction: 0.01, min_psnr_db: 35}
    "snapshots/*": {threshold: 30}
ignore: [plots/*.png]
)");
  const Tolerances t = loadTolerances(path.string());
  EXPECT_EQ(t.images.resolve("fig8.png").threshold, 20);
  EXPECT_EQ(t.images.resolve("fig8.png").max_fraction, 1e-4);
  EXPECT_EQ(t.images.resolve("video.mp4").max_fraction, 0.01);
  EXPECT_EQ(t.images.resolve("video.mp4").min_psnr_db, 35.0);
  EXPECT_EQ(t.images.resolve("video.mp4").threshold, 20);
  EXPECT_EQ(t.images.resolve("snapshots/frame_000005.png").threshold, 30);
  EXPECT_TRUE(t.fileIgnored("plots/force.png"));
  EXPECT_FALSE(t.fileIgnored("fig8.png"));
}

TEST(Tolerances, EmptyFileGivesTheDefaults) {
  test::TempDir dir;
  const Tolerances t = loadTolerances(dir.write("tol.yaml", "# nothing\n").string());
  EXPECT_EQ(t.telemetry.resolve("x").abs, 1e-6);
}

TEST(Tolerances, UnknownKeysAreRefusedAtFileLineColWithASuggestion) {
  test::TempDir dir;
  const auto errors = errorsOf("telemetry:\n  colums:\n    q1_deg: {abs: 1}\n", dir);
  ASSERT_EQ(errors.size(), 1u);
  const std::string file = (dir.path() / "tol.yaml").string();
  EXPECT_EQ(errors[0], file + ":2:3: telemetry.colums: unknown key (did you mean 'columns'?)");
}

TEST(Tolerances, EveryProblemIsReportedWithItsPosition) {
  test::TempDir dir;
  const auto errors = errorsOf(R"(telemetry:
  default: {abs: -1, rel: x}
images:
  threshold: 12.5
  max_fraction: 2
summary: 3
bogus: 1
)", dir);
  const std::string file = (dir.path() / "tol.yaml").string();
  ASSERT_EQ(errors.size(), 6u) << ::testing::PrintToString(errors);
  EXPECT_EQ(errors[0], file + ":7:1: bogus: unknown key; expected one of telemetry, summary, images, ignore");
  EXPECT_EQ(errors[1], file + ":2:18: telemetry.default.abs: must be in [0, inf], got -1");
  EXPECT_EQ(errors[2], file + ":2:27: telemetry.default.rel: expected a finite number, got 'x'");
  EXPECT_EQ(errors[3], file + ":6:10: summary: expected a map with the keys default, keys, units, ignore");
  EXPECT_EQ(errors[4], file + ":4:14: images.threshold: expected an integer, got 12.5");
  EXPECT_EQ(errors[5], file + ":5:17: images.max_fraction: must be in [0, 1], got 2");
}

TEST(Tolerances, SyntaxErrorsAndMissingFilesNameTheFile) {
  test::TempDir dir;
  const auto errors = errorsOf("telemetry: {default: [\n", dir);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind((dir.path() / "tol.yaml").string() + ":", 0), 0u) << errors[0];
  try {
    loadTolerances((dir.path() / "missing.yaml").string());
    FAIL() << "no error for a missing file";
  } catch (const ToleranceError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
  }
}

TEST(Glob, MatchesShellPatterns) {
  EXPECT_TRUE(globMatch("*", ""));
  EXPECT_TRUE(globMatch("q*_deg", "q12_deg"));
  EXPECT_FALSE(globMatch("q*_deg", "q1_desired_rad"));
  EXPECT_TRUE(globMatch("snapshots/*.png", "snapshots/frame_000005.png"));
  EXPECT_TRUE(globMatch("tau?_Nm", "tau2_Nm"));
  EXPECT_FALSE(globMatch("tau?_Nm", "tau12_Nm"));
  EXPECT_TRUE(globMatch("q[12]_deg", "q2_deg"));
  EXPECT_FALSE(globMatch("q[!12]_deg", "q2_deg"));
  EXPECT_TRUE(globMatch("q[0-9]_deg", "q7_deg"));
  EXPECT_TRUE(globMatch("a[b", "a[b")) << "an unterminated set is literal";
  EXPECT_TRUE(globMatch("timing.*", "timing.wall_s"));
  EXPECT_FALSE(globMatch("timing.*", "xtiming.wall_s"));
  EXPECT_TRUE(globMatch("*a*a*a*b", "aaaaaaaaaaaaaaaaaaaaaab"));
  EXPECT_FALSE(globMatch("*a*a*a*b", "aaaaaaaaaaaaaaaaaaaaaaa"));
}

}  // namespace
}  // namespace ccsim::compare
