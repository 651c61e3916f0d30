// Campaign files: a valid one loads; bad ones are refused with file:line:col: key.path: what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ccsim/campaign/campaign.hpp"
#include "ccsim/scenario/tree.hpp"
#include "test_support.hpp"

namespace cc = ccsim::campaign;

namespace {

const std::string kBase = std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/smoke.yaml";

// The messages loading `text` gives (empty when it loads).
std::vector<std::string> problems(const ccsim::test::TempDir& dir, const std::string& text) {
  const auto path = dir.write("c.yaml", text);
  try {
    cc::loadCampaign(path.string());
  } catch (const ccsim::scenario::ScenarioError& e) {
    return e.messages();
  }
  return {};
}

bool has(const std::vector<std::string>& msgs, const std::string& needle) {
  for (const auto& m : msgs)
    if (m.find(needle) != std::string::npos) return true;
  return false;
}

std::string dump(const std::vector<std::string>& msgs) {
  std::string s;
  for (const auto& m : msgs) s += m + "\n";
  return s;
}

}  // namespace

TEST(CampaignFile, ValidFileLoadsAndRunsAreReproducible) {
  ccsim::test::TempDir dir;
  const auto path = dir.write("c.yaml", "base: " + kBase + R"(
runs: 5
seed: 3
dispersions:
  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}
  controller.joint_pd.natural_frequency_radps: {normal: {mean: 4, std: 0.5, truncate: [3, 5]}}
  system.arm.links.1.mass_kg: {choice: [1.0, 1.2]}
  simulation.seed: per_run
criteria: ["contact.losses == 0", "attitude.max_error_deg<1"]
)");
  const cc::Campaign c = cc::loadCampaign(path.string());
  EXPECT_EQ(c.runs, 5);
  ASSERT_EQ(c.dispersions.size(), 4u);
  EXPECT_EQ(c.criteria.at(1).text, "attitude.max_error_deg < 1");
  EXPECT_NE(c.composed.find("keep_worst: 3"), std::string::npos) << c.composed;
  const auto a = cc::runInputs(c, 2), b = cc::runInputs(c, 2), other = cc::runInputs(c, 3);
  EXPECT_EQ(a.yaml, b.yaml);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, other.values);
  EXPECT_EQ(a.seed, a.values[3]);
  EXPECT_NE(a.yaml.find("mass_kg: " + a.values[0]), std::string::npos);
}

TEST(CampaignFile, UnknownKeyIsRefusedWithItsLine) {
  ccsim::test::TempDir dir;
  const auto msgs = problems(dir, "base: " + kBase + "\nruns: 2\nrunz: 3\n");
  EXPECT_TRUE(has(msgs, "c.yaml:3:1: runz: unknown key (did you mean 'runs'?)")) << dump(msgs);
}

TEST(CampaignFile, UnknownScenarioKeyInADispersionIsRefused) {
  ccsim::test::TempDir dir;
  const auto msgs = problems(dir, "base: " + kBase + R"(
runs: 2
dispersions:
  system.target.mass_kgg: {uniform: {min: 1, max: 2}}
  controller.joint_pd.kp: {uniform: {min: 1, max: 2}}
)");
  EXPECT_TRUE(has(msgs, "c.yaml:4:3: dispersions.system.target.mass_kgg: unknown scenario key 'system.target.mass_kgg' "
                        "(did you mean 'mass_kg'?)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:5:3: dispersions.controller.joint_pd.kp: unknown scenario key")) << dump(msgs);
}

TEST(CampaignFile, EmptyRangeIsRefused) {
  ccsim::test::TempDir dir;
  auto msgs = problems(dir, "base: " + kBase + "\nruns: 2\ndispersions:\n  system.target.mass_kg: {uniform: {min: 2, max: 2}}\n");
  EXPECT_TRUE(has(msgs, "c.yaml:4:36: dispersions.system.target.mass_kg.uniform: empty range: min (2) must be below max (2)"))
      << dump(msgs);
  msgs = problems(dir, "base: " + kBase +
                           "\nruns: 2\ndispersions:\n  system.target.mass_kg: {normal: {mean: 1, std: 1, truncate: [2, 1]}}\n");
  EXPECT_TRUE(has(msgs, "dispersions.system.target.mass_kg.normal.truncate: empty range")) << dump(msgs);
  msgs = problems(dir, "base: " + kBase + "\nruns: 2\ndispersions:\n  system.target.mass_kg: {choice: []}\n");
  EXPECT_TRUE(has(msgs, "dispersions.system.target.mass_kg.choice: expected a non-empty list")) << dump(msgs);
}

TEST(CampaignFile, ZeroRunsIsRefused) {
  ccsim::test::TempDir dir;
  const auto msgs = problems(dir, "base: " + kBase + "\nruns: 0\n");
  EXPECT_TRUE(has(msgs, "c.yaml:2:7: runs: expected an integer from 1 to 10000000, got '0'")) << dump(msgs);
}

TEST(CampaignFile, DispersionsOutsideTheKeysRangeOrTypeAreRefused) {
  ccsim::test::TempDir dir;
  auto msgs = problems(dir, "base: " + kBase + R"(
runs: 2
dispersions:
  system.target.mass_kg: {uniform: {min: -1, max: 2}}
  controller.law: {choice: [1, 2]}
  simulation.seed: {uniform: {min: 1, max: 2}}
  controller.joint_pd.damping_ratio: per_run
  system.arm.links.0.mass_kg: {normal: {mean: 1, std: 1, truncate: [100, 200]}}
criteria: ["capture.grasp == true"]
)");
  EXPECT_TRUE(has(msgs, "c.yaml:4:3: dispersions.system.target.mass_kg: the draws reach [-1, 2], outside the key's range"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.controller.law: scenario key 'controller.law' is not numeric")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.simulation.seed: 'simulation.seed' is an integer key: use choice or per_run"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "per_run draws an integer seed")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "keeps only")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:9:12: criteria.0: unknown summary.json key 'capture.grasp'")) << dump(msgs);
}

TEST(CampaignFile, BadBaseIsRefused) {
  ccsim::test::TempDir dir;
  auto msgs = problems(dir, "base: nowhere.yaml\nruns: 2\n");
  EXPECT_TRUE(has(msgs, "c.yaml:1:7: base: no such scenario file")) << dump(msgs);
  dir.write("bad.yaml", "extends: " + kBase + "\nsimulation: {duration_z: 1}\n");
  msgs = problems(dir, "base: bad.yaml\nruns: 2\n");
  EXPECT_TRUE(has(msgs, "bad.yaml:2:14: simulation.duration_z: unknown key")) << dump(msgs);
}

namespace {

// Every shipped campaign loads and validates (base, dispersions' keys and ranges, criteria) without running: a
// scenario change that breaks one fails here, not after an hour of runs.
TEST(CampaignFile, EveryShippedCampaignIsValid) {
  const std::filesystem::path dir = std::filesystem::path(CCSIM_SOURCE_DIR) / "scenarios" / "campaigns";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    try {
      const cc::Campaign c = cc::loadCampaign(e.path().string());
      EXPECT_GT(c.runs, 0) << e.path();
      EXPECT_FALSE(c.dispersions.empty()) << e.path();
      EXPECT_FALSE(c.criteria.empty()) << e.path();
    } catch (const ccsim::scenario::ScenarioError& err) {
      ADD_FAILURE() << e.path() << ": " << (err.messages().empty() ? "" : err.messages()[0]);
    }
  }
  EXPECT_GE(n, 5);  // paper_fig5b, robust_nonideal, ccc_target_accel, approach_speed_{ccc,robust}
}

}  // namespace
