// Campaign files: a valid one loads; bad ones are refused with file:line:col: key.path: what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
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
  system.base.mass_kg: {normal: {mean: 20, std: 1e-300}}
criteria: ["capture.grasp == true"]
)");
  EXPECT_TRUE(has(msgs, "c.yaml:4:3: dispersions.system.target.mass_kg: the draws reach [-1, 2], outside the key's range"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.controller.law: scenario key 'controller.law' is not numeric")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.simulation.seed: 'simulation.seed' is an integer key: use choice or per_run"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "per_run draws an integer seed")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "keeps only")) << dump(msgs);
  // An untruncated normal reaches the whole line: said as -inf and inf (it read "[null, null]").
  EXPECT_TRUE(has(msgs, "dispersions.system.base.mass_kg: the draws reach [-inf, inf], outside the key's range"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:10:12: criteria.0: unknown summary.json key 'capture.grasp'")) << dump(msgs);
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

// --- polar dispersions ----------------------------------------------------------------------------------------------

namespace {
const std::string kPolar = "{polar: {radius: {min: 0, max: 0.003}, angle_deg: {min: 0, max: 360}}}";
}  // namespace

TEST(CampaignFile, PolarSetsBothElementsAndRecordsRadiusAndAngle) {
  ccsim::test::TempDir dir;
  const auto path = dir.write("c.yaml", "base: " + kBase + "\nruns: 4\nseed: 8\ndispersions:\n"
                                        "  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}\n"
                                        "  system.target.velocity_mps: " + kPolar + "\n  simulation.seed: per_run\n");
  const cc::Campaign c = cc::loadCampaign(path.string());
  ASSERT_EQ(c.dispersions.size(), 3u);
  std::vector<std::string> names;
  for (const auto& col : cc::valueColumns(c)) names.push_back(col.name);
  EXPECT_EQ(names, (std::vector<std::string>{"system.target.mass_kg", "system.target.velocity_mps.0",
                                             "system.target.velocity_mps.1", "system.target.velocity_mps.radius",
                                             "system.target.velocity_mps.angle_deg", "simulation.seed"}));
  for (long k = 0; k < 4; ++k) {
    const auto in = cc::runInputs(c, k);
    ASSERT_EQ(in.values.size(), 6u);
    const double x = std::stod(in.values[1]), y = std::stod(in.values[2]), r = std::stod(in.values[3]),
                 a = std::stod(in.values[4]) * std::numbers::pi / 180;
    EXPECT_NEAR(x, r * std::cos(a), 2e-15 * r);
    EXPECT_NEAR(y, r * std::sin(a), 2e-15 * r);
    EXPECT_LE(r, 0.003);
    // Both elements in the run's effective scenario, the target's (the base's velocity_mps stays [0, 0]).
    const auto target = in.yaml.find("\n  target:");
    ASSERT_NE(target, std::string::npos);
    EXPECT_NE(in.yaml.find("    velocity_mps: [" + in.values[1] + ", " + in.values[2] + "]", target), std::string::npos)
        << in.yaml;
    EXPECT_EQ(in.seed, in.values[5]);
  }
}

TEST(CampaignFile, PolarDrawsDoNotDependOnTheOtherDispersions) {
  ccsim::test::TempDir dir;
  const std::string head = "base: " + kBase + "\nruns: 10\nseed: 21\ndispersions:\n";
  const std::string mass = "  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}\n";
  const std::string vel = "  system.target.velocity_mps: " + kPolar + "\n";
  const std::string seed = "  simulation.seed: per_run\n";
  const auto alone = cc::loadCampaign(dir.write("a.yaml", head + vel).string());
  const auto mixed = cc::loadCampaign(dir.write("b.yaml", head + seed + vel + mass).string());
  const auto without = cc::loadCampaign(dir.write("c.yaml", head + mass + seed).string());
  for (long k = 0; k < 10; ++k) {
    const auto a = cc::runInputs(alone, k), b = cc::runInputs(mixed, k), w = cc::runInputs(without, k);
    // mixed's columns: seed, velocity .0 .1 .radius .angle_deg, mass; without's: mass, seed.
    EXPECT_EQ(std::vector<std::string>(b.values.begin() + 1, b.values.begin() + 5), a.values) << k;
    EXPECT_EQ(b.values[5], w.values[0]) << k;
    EXPECT_EQ(b.values[0], w.values[1]) << k;
  }
  EXPECT_NE(cc::runInputs(alone, 3).values, cc::runInputs(alone, 4).values);
}

TEST(CampaignFile, BadPolarDispersionsAreRefusedWithTheirLines) {
  ccsim::test::TempDir dir;
  const auto msgs = problems(dir, "base: " + kBase + R"(
runs: 2
dispersions:
  system.target.mass_kg: {polar: {radius: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
  system.target.velocity_mps.0: {polar: {radius: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
  system.target: {polar: {radius: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
  system.arm.initial_angles_deg: {polar: {radius: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
  system.base.velocity_mps: {uniform: {min: 0, max: 1}}
  system.target.position_m: {polar: {radious: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
  system.target.contact_normal: {polar: {radius: {min: 2, max: 1}, angle_deg: {min: 0, max: 360, mx: 3}}}
  system.target.size_m: {polar: {radius: {min: 0.1, max: 0.2}, angle_deg: {min: 0, max: 90}}}
  system.base.position_m: {polar: {radius: {min: 0, max: .inf}, angle_deg: {min: 0, max: 720}}, relative: true}
  system.arm.mount_m: {polar: {radius: {min: -1, max: 1}, angle_deg: {min: 0, max: 90}, radius_law: areaa}}
  system.base.size_m: {polar: {radius: {min: 0, max: 1}}, uniform: {min: 0, max: 1}}
  system.slosh.initial_displacement_m: {polar: 3}
  outputs.plot_size_px: {polar: {radius: {min: 0, max: 1}, angle_deg: {min: 0, max: 360}}}
)");
  EXPECT_TRUE(has(msgs, "c.yaml:4:3: dispersions.system.target.mass_kg: polar sets a whole 2-element vector: "
                        "'system.target.mass_kg' is not a vector (it is a number)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:5:3: dispersions.system.target.velocity_mps.0: polar sets a whole 2-element vector: "
                        "name the vector ('system.target.velocity_mps'), not one of its elements")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:6:3: dispersions.system.target: polar sets a whole 2-element vector: 'system.target' is "
                        "not a vector (it is a section)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:7:3: dispersions.system.arm.initial_angles_deg: polar sets a 2-element vector of "
                        "numbers: 'system.arm.initial_angles_deg' is a list of numbers")) << dump(msgs);
  // The other kinds still refuse a whole vector, and point at polar for a 2-vector.
  EXPECT_TRUE(has(msgs, "c.yaml:8:3: dispersions.system.base.velocity_mps: 'system.base.velocity_mps' is a vector: "
                        "disperse one element ('system.base.velocity_mps.0'), or both at once with {polar: ")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:9:38: dispersions.system.target.position_m.polar.radious: unknown key (did you mean "
                        "'radius'?)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:9:37: dispersions.system.target.position_m.polar: missing 'radius'")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:10:50: dispersions.system.target.contact_normal.polar.radius: empty range: min (2) must "
                        "not exceed max (1)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:10:98: dispersions.system.target.contact_normal.polar.angle_deg.mx: unknown key (did "
                        "you mean 'max'?)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:11:3: dispersions.system.target.size_m: the draws reach [0, 0.2] x [0, 0.2], outside "
                        "the elements' range (> 0)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.base.position_m.polar.radius.max: expected a finite number, got '.inf'"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.base.position_m.polar.angle_deg: spans 720 deg: at most 360")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.base.position_m.relative: relative applies to uniform and normal draws, not "
                        "to polar")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:13:46: dispersions.system.arm.mount_m.polar.radius.min: must be >= 0 (a radius), got -1"))
      << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.arm.mount_m.polar.radius_law: expected area or linear, got 'areaa' (did you "
                        "mean 'area'?)")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.base.size_m.uniform: expected exactly one of uniform, normal, choice, polar: "
                        "'uniform' beside polar")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "dispersions.system.base.size_m.polar: missing 'angle_deg'")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:15:48: dispersions.system.slosh.initial_displacement_m.polar: expected {radius: {min: A, "
                        "max: B}, angle_deg: {min: A, max: B}}")) << dump(msgs);
  EXPECT_TRUE(has(msgs, "c.yaml:16:3: dispersions.outputs.plot_size_px: polar sets a 2-element vector of numbers: "
                        "'outputs.plot_size_px' is a vector of integers")) << dump(msgs);
  EXPECT_EQ(msgs.size(), 19u) << dump(msgs);
}

TEST(CampaignFile, PolarAcceptsEqualBoundsAndRefusesAnElementDispersedBeside) {
  ccsim::test::TempDir dir;
  // min = max: a fixed speed, or a fixed direction; radius_law: linear.
  const auto ok = dir.write("ok.yaml", "base: " + kBase + R"(
runs: 2
dispersions:
  system.target.velocity_mps: {polar: {radius: {min: 0.002, max: 0.002}, angle_deg: {min: 90, max: 90}}}
  system.base.velocity_mps: {polar: {radius: {min: 0, max: 0.01}, angle_deg: {min: -45, max: 45}, radius_law: linear}}
)");
  const cc::Campaign c = cc::loadCampaign(ok.string());
  ASSERT_EQ(c.dispersions.size(), 2u);
  EXPECT_TRUE(c.dispersions[1].dist.radius_linear);
  const auto in = cc::runInputs(c, 1);
  EXPECT_EQ(std::vector<std::string>(in.values.begin(), in.values.begin() + 4),
            (std::vector<std::string>{"0", "0.002", "0.002", "90"}));
  // The vector set whole and one of its elements too: refused, naming both places.
  const auto msgs = problems(dir, "base: " + kBase + "\nruns: 2\ndispersions:\n  system.target.velocity_mps: " + kPolar +
                                      "\n  system.target.velocity_mps.1: {uniform: {min: 0, max: 1}}\n");
  EXPECT_TRUE(has(msgs, "c.yaml:5:3: dispersions.system.target.velocity_mps.1: 'system.target.velocity_mps' is set whole "
                        "by its polar dispersion (" + dir.path().string() + "/c.yaml:4:3): disperse either the vector or "
                        "its elements")) << dump(msgs);
  EXPECT_EQ(msgs.size(), 1u) << dump(msgs);
}
