// Every class of validation error names the file, line, column and key path.
// The minimal scenario in scenario_fixture.hpp has known line numbers; each test breaks one thing.
#include <gtest/gtest.h>

#include "scenario_fixture.hpp"

using ccsim::test::hasError;
using ccsim::test::loadErrors;
using ccsim::test::TempDir;
using ccsim::test::withExtra;
using ccsim::test::withLine;

class Validation : public ::testing::Test {
 protected:
  TempDir dir;
  std::string file() const { return (dir.path() / "s.yaml").string(); }
  std::string at(int line, int col) const { return file() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": "; }
};

TEST_F(Validation, MinimalScenarioIsValid) {
  EXPECT_TRUE(loadErrors(dir, ccsim::test::joinLines(ccsim::test::minimalLines())).empty());
}

TEST_F(Validation, SyntaxError) {
  const auto errors = loadErrors(dir, withLine(8, "    mount_m: [0, 0.16"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind(file() + ":", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("YAML syntax error"), std::string::npos);
}

TEST_F(Validation, UnknownKeyWithDidYouMean) {
  const auto errors = loadErrors(dir, withLine(5, "    mas_kg: 19.7"));
  EXPECT_TRUE(hasError(errors, at(5, 5) + "system.base.mas_kg: ", "unknown key (did you mean 'mass_kg'?)"));
  // ... and then the real key is missing, reported at the map that lacks it.
  EXPECT_TRUE(hasError(errors, at(5, 5) + "system.base.mass_kg: ", "missing required key"));
}

TEST_F(Validation, UnknownTopLevelSection) {
  const auto errors = loadErrors(dir, withExtra("controler:\n  law: joint_pd\n"));
  EXPECT_TRUE(hasError(errors, at(19, 1) + "controler: ", "did you mean 'controller'?"));
}

TEST_F(Validation, UnknownKeyWithoutCloseMatchHasNoSuggestion) {
  const auto errors = loadErrors(dir, withExtra("render:\n  zzzzzzzz: 1\n"));
  ASSERT_TRUE(hasError(errors, at(20, 3) + "render.zzzzzzzz: ", "unknown key"));
  EXPECT_EQ(errors[0].find("did you mean"), std::string::npos);
}

TEST_F(Validation, MissingRequiredKey) {
  const auto errors = loadErrors(dir, withLine(13, "    angle_deg: 0"));
  EXPECT_TRUE(hasError(errors, at(13, 5) + "system.target.mass_kg: ", "missing required key"));
}

TEST_F(Validation, MissingRequiredSection) {
  auto lines = ccsim::test::minimalLines();
  lines.resize(15);  // drop trajectory
  const auto errors = loadErrors(dir, ccsim::test::joinLines(lines));
  EXPECT_TRUE(hasError(errors, at(1, 1) + "trajectory: ", "missing required key"));
}

TEST_F(Validation, WrongTypes) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(5, "    mass_kg: heavy")), at(5, 14) + "system.base.mass_kg: ",
                       "expected a number, got 'heavy'"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(5, "    mass_kg: \"19.7\"")), at(5, 14) + "system.base.mass_kg: ",
                       "expected a number"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(5, "    mass_kg: [1, 2]")), at(5, 14) + "system.base.mass_kg: ",
                       "expected a number, got a list"));
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  enabled: maybe\n")), at(20, 12) + "render.enabled: ",
                       "expected true or false"));
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  width: 640.5\n")), at(20, 10) + "render.width: ",
                       "expected an integer, got '640.5'"));
  EXPECT_TRUE(hasError(loadErrors(dir, ccsim::test::joinLines(ccsim::test::minimalLines()), {{"system.base=3"}}),
                       "<command line --set #1>:1:1: system.base: ", "expected a map"));
}

TEST_F(Validation, NonFiniteValues) {
  for (const char* bad : {".inf", "-.inf", ".nan", "1e999"}) {
    EXPECT_TRUE(hasError(loadErrors(dir, withLine(6, std::string("    inertia_kgm2: ") + bad)),
                         at(6, 19) + "system.base.inertia_kgm2: ", "must be a finite number"))
        << bad;
  }
}

TEST_F(Validation, OutOfRangeValues) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(5, "    mass_kg: -19.7")), at(5, 14) + "system.base.mass_kg: ",
                       "out of range: must be >= 1e-06 and <= 1e+09, got '-19.7'"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(2, "  step_s: 0\n  duration_s: 1")), at(2, 11) + "simulation.step_s: ",
                       "out of range: must be > 0 and <= 0.01"));
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  fps: 0\n")), at(20, 8) + "render.fps: ",
                       "out of range: must be >= 1 and <= 240"));
}

TEST_F(Validation, ActuatorLimitsAndBrakesArePositiveAndFinite) {
  const std::string link = "      - {mass_kg: 0.23, inertia_kgm2: 0.028, joint_to_com_m: 0.185, com_to_next_m: 0.185, ";
  const int col = static_cast<int>(link.size() + std::string("max_torque_Nm: ").size()) + 1;
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(10, link + "max_torque_Nm: 0}")),
                       at(10, col) + "system.arm.links.0.max_torque_Nm: ", "out of range: must be > 0"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(10, link + "max_torque_Nm: .inf}")),
                       at(10, col) + "system.arm.links.0.max_torque_Nm: ", "must be a finite number"));
  const std::string wheels = "    initial_angles_deg: [0]\n  wheels:\n    - {inertia_kgm2: 0.01, max_momentum_Nms: ";
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(11, wheels + "-1}")), at(13, 46) + "system.wheels.0.max_momentum_Nms: ",
                       "out of range: must be > 0"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(11, "    initial_angles_deg: [0]\n    brakes: {holding_torque_Nm: .nan}")),
                       at(12, 33) + "system.arm.brakes.holding_torque_Nm: ", "must be a finite number"));
}

TEST_F(Validation, OddFrameSizeForYuv420) {
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  width: 641\n")), at(20, 10) + "render.width: ",
                       "must be even"));
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  height: 100000\n")), at(20, 11) + "render.height: ",
                       "out of range"));
}

TEST_F(Validation, WrongVectorLength) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(15, "    position_m: [0, 1.2, 3]")), at(15, 17) +
                       "system.target.position_m: ", "wrong length: expected 2 numbers, got 3"));
}

TEST_F(Validation, VectorElementsAreChecked) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(15, "    position_m: [0, abc]")), at(15, 21) +
                       "system.target.position_m.1: ", "expected a number"));
}

TEST_F(Validation, ListItemCountAndItemKeys) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(10, "      []")), at(10, 7) + "system.arm.links: ",
                       "expected 1 to 7 items, got 0"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(10, "      - {mass_kg: 0.23, inertia_kgm2: 0.028, joint_to_com_m: 0.185}")),
                       at(10, 9) + "system.arm.links.0.com_to_next_m: ", "missing required key"));
}

TEST_F(Validation, UnknownEnumValueWithDidYouMean) {
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  camera: {preset: top_dwn}\n")), at(20, 20) +
                       "render.camera.preset: ", "unknown value 'top_dwn' (did you mean 'top_down'?)"));
}

TEST_F(Validation, MissingReferencedFileNamesTheResolvedPath) {
  const auto errors = loadErrors(dir, withExtra("render:\n  font: fonts/missing.ttf\n"));
  EXPECT_TRUE(hasError(errors, at(20, 9) + "render.font: ",
                       "no such file: " + (dir.path() / "fonts/missing.ttf").string()));
}

TEST_F(Validation, ReferencedFileResolvesRelativeToItsFile) {
  dir.write("fonts/f.ttf", "not really a font, but a file");
  EXPECT_TRUE(loadErrors(dir, withExtra("render:\n  font: fonts/f.ttf\n")).empty());
}

TEST_F(Validation, IncludeCycle) {
  dir.write("other.yaml", "extends: s.yaml\n");
  const auto errors = loadErrors(dir, "extends: other.yaml\n" + ccsim::test::joinLines(ccsim::test::minimalLines()));
  EXPECT_TRUE(hasError(errors, (dir.path() / "other.yaml").string() + ":1:10: extends: ", "include cycle"));
}

TEST_F(Validation, EveryProblemIsReportedAtOnce) {
  auto lines = ccsim::test::minimalLines();
  lines[4] = "    mass_kg: -1";        // line 5
  lines[13] = "    inertia_kgm2: .nan";  // line 14
  const auto errors = loadErrors(dir, ccsim::test::joinLines(lines) + "bogus: 1\n");
  EXPECT_EQ(errors.size(), 3u);
  EXPECT_TRUE(hasError(errors, at(5, 14), "out of range"));
  EXPECT_TRUE(hasError(errors, at(14, 19), "finite"));
  EXPECT_TRUE(hasError(errors, at(19, 1) + "bogus: ", "unknown key"));
}

TEST_F(Validation, ListLengthsThatMustAgree) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(11, "    initial_angles_deg: [0, 1]")), at(11, 25) +
                       "system.arm.initial_angles_deg: ", "expected one angle per link (1), got 2"));
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(18, "  joint_goal_deg: [1, 2, 3]")), at(18, 19) +
                       "trajectory.joint_goal_deg: ", "expected one angle per link (1), got 3"));
}

TEST_F(Validation, ControlPeriodMustBeWholeSteps) {
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("controller:\n  manipulator_rate_hz: 3000\n")), at(20, 24) +
                       "controller.manipulator_rate_hz: ", "whole number of simulation.step_s steps"));
}

// The spacecraft loop runs every n-th manipulator tick: 500 Hz against 333.33 Hz would tick it every 6 ms while the gyro
// integrates over 3 ms (the attitude at half speed: found by a review, measured on reach_7dof).
TEST_F(Validation, SpacecraftPeriodMustBeWholeManipulatorPeriods) {
  const auto errors = loadErrors(dir, ccsim::test::joinLines(ccsim::test::minimalLines()),
                                 {{"simulation.step_s=1e-3"}, {"controller.manipulator_rate_hz=500"},
                                  {"controller.spacecraft_rate_hz=333.3333333333333"}});
  EXPECT_TRUE(hasError(errors, "<command line --set #3>:1:1: controller.spacecraft_rate_hz: ",
                       "whole number of manipulator periods"));
  EXPECT_TRUE(loadErrors(dir, ccsim::test::joinLines(ccsim::test::minimalLines()),
                         {{"simulation.step_s=1e-3"}, {"controller.manipulator_rate_hz=500"},
                          {"controller.spacecraft_rate_hz=250"}})
                  .empty());
}

// A spatial task law needs the EE's goal point and enough actuators for its 9 coordinates: invalid scenarios (exit 3),
// caught by `validate`, not at run time.
TEST_F(Validation, SpatialTaskLawsNeedTheirGoalAndTheirActuators) {
  const std::string spatial = std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/spatial_7joint.yaml";
  auto errors = [&](std::vector<ccsim::scenario::Override> o) {
    try {
      (void)ccsim::scenario::loadScenario(spatial, o);
    } catch (const ccsim::scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errors({{"controller.law=mbpd"}}).find("trajectory.ee_goal_xyz_m: missing required key"), std::string::npos);
  EXPECT_NE(errors({{"controller.law=ccc"}, {"trajectory.ee_goal_xyz_m=[1, 0, 1]"}, {"system.spatial.wheels=[]"}})
                .find("needs at least 6 joints and 9 actuators; the system has 7 joint(s) and 0 wheel(s)"),
            std::string::npos);
  EXPECT_EQ(errors({{"controller.law=impedance"}, {"trajectory.ee_goal_xyz_m=[1, 0, 1]"}}), "");
}

TEST_F(Validation, OverrideErrorsPointAtTheCommandLine) {
  const auto errors = loadErrors(dir, ccsim::test::joinLines(ccsim::test::minimalLines()),
                                 {{"system.base.mass_kg=-3"}, {"render.widht=10"}});
  EXPECT_TRUE(hasError(errors, "<command line --set #1>:1:1: system.base.mass_kg: ", "out of range"));
  EXPECT_TRUE(hasError(errors, "<command line --set #2>:1:1: render.widht: ", "did you mean 'width'?"));
}

TEST_F(Validation, AntialiasingIsOneOfTheNamedModes) {
  EXPECT_TRUE(hasError(loadErrors(dir, withExtra("render:\n  antialiasing: msaa2\n")), at(20, 17) + "render.antialiasing: ",
                       "unknown value 'msaa2'"));
  EXPECT_TRUE(loadErrors(dir, withExtra("render:\n  antialiasing: none\n")).empty());
}

TEST_F(Validation, JointGoalIsRequiredOnlyByJointPd) {
  auto lines = ccsim::test::minimalLines();
  lines.pop_back();  // drop trajectory.joint_goal_deg (line 18)
  EXPECT_TRUE(hasError(loadErrors(dir, ccsim::test::joinLines(lines)), at(17, 3) + "trajectory.joint_goal_deg: ",
                       "missing required key"));
  // A task law needs no joint goal; on this one-link arm without wheels it needs more actuators (and says so), but
  // not trajectory.joint_goal_deg.
  const auto ccc = loadErrors(dir, ccsim::test::joinLines(lines) + "controller:\n  law: ccc\n");
  ASSERT_EQ(ccc.size(), 1u);
  EXPECT_NE(ccc[0].find("controller.law: ccc controls the attitude and the EE pose"), std::string::npos) << ccc[0];
}

TEST_F(Validation, ContactNormalMustBeUnit) {
  EXPECT_TRUE(hasError(loadErrors(dir, withLine(15, "    position_m: [0, 1.2]\n    contact_normal: [0, 2]")),
                       at(16, 21) + "system.target.contact_normal: ", "must be a unit vector"));
}

// A run is a whole number of steps, at least one and at most 1e10: a step of 1e-300 s would overflow the step count
// (a run of -9.2e18 steps that writes an empty telemetry and exits 0), and a duration between two steps must not be
// silently rounded.
TEST_F(Validation, StepCountMustBeWholeAndBounded) {
  auto contains = [](const std::vector<std::string>& errors, const std::string& where, const std::string& what) {
    for (const auto& e : errors)
      if (e.find(where) != std::string::npos && e.find(what) != std::string::npos) return true;
    return false;
  };
  const auto tiny = loadErrors(dir, withLine(2, "  duration_s: 1\n  step_s: 1.0e-300"));
  EXPECT_TRUE(contains(tiny, file() + ":3:", "simulation.step_s: duration_s / step_s = 1e+300 steps: a run is 1 to 1e10"))
      << (tiny.empty() ? "" : tiny[0]);
  const auto between = loadErrors(dir, withLine(2, "  duration_s: 1.00005"));
  EXPECT_TRUE(contains(between, file() + ":2:", "simulation.duration_s: must be a whole number of simulation.step_s"))
      << (between.empty() ? "" : between[0]);
  EXPECT_TRUE(loadErrors(dir, withLine(2, "  duration_s: 1.0001")).empty());  // 10001 steps
}

// What `run` would otherwise fail on later, without file:line, is caught by validation: a task law on an arm that
// cannot realise it, absurd masses, a camera with no view direction, a Fig. 8 time past the run, and (spatially) an
// inertia that is not positive definite or a joint axis of zero length.
TEST_F(Validation, WhatTheRunCannotDoIsCaughtBeforeIt) {
  auto contains = [](const std::vector<std::string>& errors, const std::string& where, const std::string& what) {
    for (const auto& e : errors)
      if (e.find(where) != std::string::npos && e.find(what) != std::string::npos) return true;
    return false;
  };
  auto first = [](const std::vector<std::string>& e) { return e.empty() ? std::string("(no error)") : e[0]; };
  // The minimal scenario has one link and no wheel: fine for joint_pd, not for a task law.
  const auto law = loadErrors(dir, withExtra("controller:\n  law: ccc\n"));
  EXPECT_TRUE(contains(law, file() + ":20:", "controller.law: ccc controls the attitude and the EE pose")) << first(law);
  const auto heavy = loadErrors(dir, withLine(5, "    mass_kg: 1.0e30"));
  EXPECT_TRUE(contains(heavy, file() + ":5:", "system.base.mass_kg")) << first(heavy);
  const auto light = loadErrors(dir, withLine(13, "    mass_kg: 1.0e-300"));
  EXPECT_TRUE(contains(light, file() + ":13:", "system.target.mass_kg")) << first(light);
  const auto cam = loadErrors(dir, withExtra("render:\n  camera:\n    preset: custom\n    eye_m: [0, 0, 1]\n"
                                             "    target_m: [0, 0, 1]\n"));
  EXPECT_TRUE(contains(cam, file() + ":22:", "render.camera.eye_m: the camera's eye is the point it looks at"))
      << first(cam);
  const auto fig8 = loadErrors(dir, withExtra("outputs:\n  fig8:\n    panel_times_s: [0, 0.5, 1.0e300]\n"));
  EXPECT_TRUE(contains(fig8, file() + ":21:", "outputs.fig8.panel_times_s: a panel's time is past the end of the run"))
      << first(fig8);
  // outputs.fig8's labels: one a panel (here 2 times, 3 labels), or 3 without times (no gripper here).
  const auto labels = loadErrors(dir, withExtra("outputs:\n  fig8:\n    panel_times_s: [0, 0.5]\n"
                                                "    labels: [a, b, c]\n"));
  EXPECT_TRUE(contains(labels, file() + ":22:", "outputs.fig8.labels: one label a panel: 2 panel_times_s, 3 labels"))
      << first(labels);
  const auto four = loadErrors(dir, withExtra("outputs:\n  fig8: {labels: [a, b, c, d]}\n"));
  EXPECT_TRUE(contains(four, file() + ":20:18:", "outputs.fig8.labels: without panel_times_s the figure has 3 panels, got 4"))
      << first(four);
  const auto narrow = loadErrors(dir, withExtra("outputs:\n  fig8: {width_px: 150}\n"));
  EXPECT_TRUE(contains(narrow, file() + ":20:20:", "outputs.fig8.width_px: panels of 50 px (3 a row): at least 64 px each"))
      << first(narrow);
  const auto nested = loadErrors(dir, withExtra("outputs:\n  fig8: {labels: [[a], b, c]}\n"));
  EXPECT_TRUE(contains(nested, file() + ":20:19:", "outputs.fig8.labels.0: expected a string")) << first(nested);
  // `fig8: false` stands for `fig8: {enabled: false}`; another scalar is not a bool and not a map.
  EXPECT_TRUE(loadErrors(dir, withExtra("outputs:\n  fig8: false\n")).empty());
  const auto maybe = loadErrors(dir, withExtra("outputs:\n  fig8: maybe\n"));
  EXPECT_TRUE(contains(maybe, file() + ":20:9:", "outputs.fig8: expected a map of keys")) << first(maybe);
  // A snapshot past the last frame (1 s at 30 fps: frame 29, t = 0.967 s) is refused, not silently skipped.
  const auto snap = loadErrors(dir, withExtra("outputs:\n  snapshot_times_s: [0.5, 1.0]\n"));
  EXPECT_TRUE(contains(snap, file() + ":20:", "outputs.snapshot_times_s.1: a snapshot's time is past the run's last frame"))
      << first(snap);
  EXPECT_TRUE(loadErrors(dir, withExtra("outputs:\n  snapshot_times_s: [0.5, 0.98]\n")).empty());  // frame 29
  // Spatial: the 7-joint test system with one link's inertia made indefinite and another's axis zero.
  const std::string spatial = std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/spatial_7joint.yaml";
  std::vector<std::string> sp;
  try {
    ccsim::scenario::loadScenario(spatial, {{"system.spatial.links.0.inertia_kgm2=[1, 1, 1, 2, 0, 0]"},
                                            {"system.spatial.links.1.axis=[0, 0, 0]"}});
  } catch (const ccsim::scenario::ScenarioError& e) {
    sp = e.messages();
  }
  EXPECT_TRUE(contains(sp, "system.spatial.links.0.inertia_kgm2", "must be positive definite")) << first(sp);
  EXPECT_TRUE(contains(sp, "system.spatial.links.1.axis", "has no direction")) << first(sp);
  // The spatial initial state: one entry per wheel and per joint, or none.
  std::vector<std::string> init;
  try {
    ccsim::scenario::loadScenario(spatial, {{"system.spatial.initial.wheel_rates_dps=[1, 2]"},
                                            {"system.spatial.initial.joint_angles_deg=[1, 2, 3, 4, 5, 6, 7]"},
                                            {"system.spatial.initial.joint_rates_dps=[1]"}});
  } catch (const ccsim::scenario::ScenarioError& e) {
    init = e.messages();
  }
  EXPECT_TRUE(contains(init, "system.spatial.initial.wheel_rates_dps", "one entry per wheel (4) or none, got 2"))
      << first(init);
  EXPECT_TRUE(contains(init, "system.spatial.initial.joint_rates_dps", "one entry per link (7) or none, got 1"))
      << first(init);
  EXPECT_EQ(init.size(), 2u) << first(init);  // seven joint angles for seven links are right
  // The spatial target: a tensor that is not positive definite, a fixture normal without a direction.
  std::vector<std::string> tgt;
  try {
    ccsim::scenario::loadScenario(spatial, {{"system.spatial.target.enabled=true"},
                                            {"system.spatial.target.inertia_kgm2=[1, 1, 1, 0, 0, 3]"},
                                            {"system.spatial.target.fixture_normal=[0, 0, 0]"}});
  } catch (const ccsim::scenario::ScenarioError& e) {
    tgt = e.messages();
  }
  EXPECT_TRUE(contains(tgt, "system.spatial.target.inertia_kgm2", "must be positive definite")) << first(tgt);
  EXPECT_TRUE(contains(tgt, "system.spatial.target.fixture_normal", "has no direction")) << first(tgt);
}

// Key paths keep their list index (0-based, as --set writes them).
TEST_F(Validation, ListItemErrorsKeepTheirIndex) {
  const auto errors = loadErrors(dir, withExtra("render:\n  panels:\n    - {plot: force}\n"
                                                "    - {plot: force, rect: [0.8, 0.1, 0.5, 0.2]}\n"));
  bool found = false;
  for (const auto& e : errors)
    found = found || (e.find(file() + ":22:") != std::string::npos && e.find("render.panels.1.rect: ") != std::string::npos);
  EXPECT_TRUE(found) << (errors.empty() ? "(no error)" : errors[0]);
}

// A value echoed in a message is escaped (control bytes and invalid UTF-8 as \xNN; valid UTF-8
// kept) and cut after 80 characters with its length, so that binary bytes or a 20 MB value never reach the terminal.
TEST_F(Validation, EchoedValuesAreEscapedAndCut) {
  const auto bad = loadErrors(dir, withExtra("render:\n  fps: \"a\\x01\\xffé\"\n"));
  ASSERT_FALSE(bad.empty());
  EXPECT_NE(bad[0].find("render.fps: "), std::string::npos) << bad[0];
  EXPECT_NE(bad[0].find("a\\x01"), std::string::npos) << bad[0];
  EXPECT_EQ(bad[0].find('\x01'), std::string::npos) << bad[0];
  EXPECT_NE(bad[0].find("é"), std::string::npos) << bad[0];  // valid UTF-8 passes through
  const auto long_value = loadErrors(dir, withExtra("render:\n  antialiasing: " + std::string(100000, 'x') + "\n"));
  ASSERT_FALSE(long_value.empty());
  EXPECT_LT(long_value[0].size(), 400u) << long_value[0].substr(0, 400);
  EXPECT_NE(long_value[0].find("... (100000 bytes)"), std::string::npos);
}
