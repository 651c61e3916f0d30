// Loading whole scenarios: units, defaults, the effective scenario, and the schema document.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/schema.hpp"
#include "scenario_fixture.hpp"
#include "test_support.hpp"

using namespace ccsim::scenario;
using ccsim::test::TempDir;

namespace {
const std::string kDemo = std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml";
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(Load, DemoScenarioCarriesTableI) {
  const auto loaded = loadScenario(kDemo);
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.name, "approach_joint_pd");
  EXPECT_DOUBLE_EQ(s.system.base.mass_kg, 19.7);
  EXPECT_DOUBLE_EQ(s.system.base.inertia_kgm2, 0.616);
  ASSERT_EQ(s.system.arm.links.size(), 3u);
  EXPECT_DOUBLE_EQ(s.system.arm.links[2].mass_kg, 1.15);
  EXPECT_DOUBLE_EQ(s.system.arm.links[2].com_to_next_m, 0.144);
  EXPECT_DOUBLE_EQ(s.system.arm.mount_m[1], 0.16);
  EXPECT_DOUBLE_EQ(s.system.target.mass_kg, 16.7);
  EXPECT_DOUBLE_EQ(s.system.contact.stiffness_Npm, 1.0e6);
  // Degrees in the file, radians in the structs.
  EXPECT_DOUBLE_EQ(s.system.arm.initial_angles_rad[0], -67.102 * kDeg);
  EXPECT_DOUBLE_EQ(s.trajectory.joint_goal_rad[2], 55.532 * kDeg);
}

TEST(Load, DefaultsAreFilledIntoTheEffectiveScenario) {
  TempDir dir;
  const auto path = dir.write("s.yaml", ccsim::test::joinLines(ccsim::test::minimalLines()));
  const auto loaded = loadScenario(path.string());
  EXPECT_DOUBLE_EQ(loaded.scenario.simulation.step_s, 1.0e-4);
  EXPECT_EQ(loaded.scenario.render.width, 1280);
  EXPECT_EQ(loaded.scenario.controller.law, "joint_pd");
  const Node* render = loaded.effective.find("render");
  ASSERT_NE(render, nullptr);
  ASSERT_NE(render->find("fps"), nullptr);
  EXPECT_EQ(render->find("fps")->scalar, "30");
  EXPECT_EQ(render->find("font")->scalar, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
}

TEST(Load, EffectiveScenarioReloadsToTheSameScenario) {
  TempDir dir;
  const auto first = loadScenario(kDemo, {{"system.base.mass_kg=20.5"}, {"render.width=640"}});
  const auto path = dir.write("effective.yaml", emitYaml(first.effective));
  const auto second = loadScenario(path.string());
  EXPECT_EQ(emitYaml(first.effective), emitYaml(second.effective));
  EXPECT_DOUBLE_EQ(second.scenario.system.base.mass_kg, 20.5);
  EXPECT_EQ(second.scenario.render.width, 640);
  EXPECT_EQ(second.scenario.system.arm.initial_angles_rad, first.scenario.system.arm.initial_angles_rad);
}

// A log's effective scenario from before outputs.fig8 became a section and before render.look is read as that run
// was made: its fig8 flag and times moved into the section, the plain look it was drawn in. Today's effective
// scenario is unchanged by the upgrade.
TEST(Load, AnEarlierEffectiveScenarioIsReadAsItWasMade) {
  const auto today = loadScenario(kDemo, {{"render.look=realistic"}});
  Node old = today.effective;
  Node* out = old.find("outputs");
  Node* render = old.find("render");
  ASSERT_NE(out, nullptr);
  ASSERT_NE(render, nullptr);
  Node flag;
  flag.kind = Node::Kind::Scalar;
  flag.scalar = "false";
  Node times = parseYaml("[0, 0.5, 1.0]", "old");
  out->set("fig8", flag);
  out->set("fig8_times_s", times);
  render->erase("look");
  const auto loaded = loadScenarioText(emitYaml(old), "old.h5:/scenario", kDemo);
  EXPECT_FALSE(loaded.scenario.outputs.fig8.enabled);
  EXPECT_EQ(loaded.scenario.outputs.fig8.panel_times_s, (std::vector<double>{0, 0.5, 1.0}));
  EXPECT_EQ(loaded.scenario.render.look, "plain");
  EXPECT_EQ(loaded.effective.find("outputs")->find("fig8_times_s"), nullptr);
  Node current = today.effective;
  upgradeEffective(current);
  EXPECT_EQ(emitYaml(current), emitYaml(today.effective));
  EXPECT_EQ(loadScenarioText(emitYaml(today.effective), "new.h5:/scenario", kDemo).scenario.render.look, "realistic");
}

// A log's effective scenario from before the settling metrics had a section of their own: the bands of
// capture.stabilised_time_s, under controller.capture, become metrics.capture's settling bands with their values.
TEST(Load, AnEarlierEffectiveScenarioKeepsItsSettlingBands) {
  const auto today = loadScenario(kDemo);
  Node old = today.effective;
  old.erase("metrics");
  Node* cap = old.find("controller")->find("capture");
  ASSERT_NE(cap, nullptr);
  cap->set("stabilised_speed_mps", parseYaml("0.002", "old"));
  cap->set("stabilised_rate_dps", parseYaml("0.5", "old"));
  const auto loaded = loadScenarioText(emitYaml(old), "old.h5:/scenario", kDemo);
  EXPECT_DOUBLE_EQ(loaded.scenario.metrics.capture.settled_speed_mps, 0.002);
  EXPECT_DOUBLE_EQ(loaded.scenario.metrics.capture.settled_rate_radps, 0.5 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(loaded.scenario.metrics.capture.hold_s, 2.0);  // the rest: today's defaults
  EXPECT_EQ(loaded.effective.find("controller")->find("capture")->find("stabilised_speed_mps"), nullptr);
}

TEST(Load, OverridesReachTheStructs) {
  const auto loaded = loadScenario(kDemo, {{"trajectory.duration_s=3"}, {"system.arm.links.1.mass_kg=0.5"},
                                           {"outputs.video=false"}});
  EXPECT_DOUBLE_EQ(loaded.scenario.trajectory.duration_s, 3.0);
  EXPECT_DOUBLE_EQ(loaded.scenario.system.arm.links[1].mass_kg, 0.5);
  EXPECT_FALSE(loaded.scenario.outputs.video);
}

TEST(Load, EveryShippedScenarioIsValid) {
  for (const char* rel : {"/scenarios/demo/approach_joint_pd.yaml", "/scenarios/tests/smoke.yaml"}) {
    const std::string path = std::string(CCSIM_SOURCE_DIR) + rel;
    EXPECT_NO_THROW(loadScenario(path)) << path;
  }
}

TEST(Schema, DocsEmbedTheCurrentReference) {
  // docs/scenarios.md holds the output of `ccsim schema` between two markers; regenerate with
  // scripts/update-docs.sh when the schema changes.
  const std::string doc = ccsim::test::readFile(std::string(CCSIM_SOURCE_DIR) + "/docs/scenarios.md");
  const std::string begin = "<!-- BEGIN GENERATED: ccsim schema -->\n";
  const std::string end = "<!-- END GENERATED -->";
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), schemaMarkdown())
      << "docs/scenarios.md is out of date: run scripts/update-docs.sh";
}

TEST(Schema, EditDistance) {
  EXPECT_EQ(editDistance("mass_kg", "mass_kg"), 0);
  EXPECT_EQ(editDistance("mas_kg", "mass_kg"), 1);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

// ccc_robust's contact threshold (engine/scenario/src/build.cpp; docs/control.md, "Supervisor"): by default
// controller.ccc_robust.contact_threshold_sigmas (5) × sensors.force_sigma_N, so that raising the F/T noise raises it;
// an explicit contact_threshold_N wins. The expected values are the documented ones (Table III's σ_F = 0.0077 N,
// 5σ = 0.0385 N), not read back from the loader.
TEST(Load, RobustContactThresholdDefaultsToFiveSigmaOfTheForceNoise) {
  const std::string robust = std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml";
  const auto as_written = loadScenario(robust).scenario;
  ASSERT_DOUBLE_EQ(as_written.sensors.force_sigma_N, 0.0077);
  EXPECT_DOUBLE_EQ(as_written.controller.ccc_robust.contact_threshold_N, 5 * 0.0077);
  EXPECT_NEAR(as_written.controller.ccc_robust.contact_threshold_N, 0.0385, 1e-15);  // the value the scenarios set before

  // σ doubled: the threshold doubles.
  const auto doubled = loadScenario(robust, {{"sensors.force_sigma_N=0.0154"}}).scenario;
  EXPECT_DOUBLE_EQ(doubled.controller.ccc_robust.contact_threshold_N,
                   2 * as_written.controller.ccc_robust.contact_threshold_N);
  // ×5 (tests/app/touch_detection_test.cpp's case): 5 × 0.0385 N.
  EXPECT_DOUBLE_EQ(loadScenario(robust, {{"sensors.force_sigma_N=0.0385"}}).scenario.controller.ccc_robust.contact_threshold_N,
                   5 * 0.0385);
  // The multiplier is the scenario's.
  EXPECT_DOUBLE_EQ(loadScenario(robust, {{"controller.ccc_robust.contact_threshold_sigmas=3"}})
                       .scenario.controller.ccc_robust.contact_threshold_N,
                   3 * 0.0077);
  // An explicit threshold wins, whatever σ and the multiplier.
  const auto explicit_n = loadScenario(robust, {{"sensors.force_sigma_N=0.0154"},
                                                {"controller.ccc_robust.contact_threshold_sigmas=3"},
                                                {"controller.ccc_robust.contact_threshold_N=0.1"}})
                              .scenario;
  EXPECT_DOUBLE_EQ(explicit_n.controller.ccc_robust.contact_threshold_N, 0.1);
  EXPECT_DOUBLE_EQ(explicit_n.sensors.force_sigma_N, 0.0154);  // σ itself is still the one set
  // The paper's CCC keeps its own fixed threshold (fig5b's 0.0385 N as written): σ does not move it.
  const std::string fig5b = std::string(CCSIM_SOURCE_DIR) + "/scenarios/paper/fig5b_ccc_nonideal.yaml";
  EXPECT_DOUBLE_EQ(loadScenario(fig5b, {{"sensors.force_sigma_N=0.0154"}}).scenario.controller.ccc.contact_threshold_N,
                   0.0385);
}

TEST(Load, RobustContactThresholdFollowsSigmaThroughTheEffectiveScenario) {
  // A run's scenario.yaml reloaded with σ changed: the default still follows σ (the effective scenario does not pin
  // the threshold it computed), and an explicit one stays pinned.
  TempDir dir;
  const std::string robust = std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml";
  for (const bool pinned : {false, true}) {
    std::vector<Override> o;
    if (pinned) o.push_back({"controller.ccc_robust.contact_threshold_N=0.05"});
    const auto first = loadScenario(robust, o);
    const auto path = dir.write(pinned ? "pinned.yaml" : "default.yaml", emitYaml(first.effective));
    const auto again = loadScenario(path.string()).scenario;
    EXPECT_DOUBLE_EQ(again.controller.ccc_robust.contact_threshold_N,
                     first.scenario.controller.ccc_robust.contact_threshold_N) << pinned;
    const auto noisier = loadScenario(path.string(), {{"sensors.force_sigma_N=0.0154"}}).scenario;
    EXPECT_DOUBLE_EQ(noisier.controller.ccc_robust.contact_threshold_N, pinned ? 0.05 : 5 * 0.0154) << pinned;
  }
}
