#pragma once
// Helpers of the end-to-end campaign tests: a short base scenario, campaign files, timing-free views of the outputs.
#include <filesystem>
#include <sstream>
#include <string>

#include "run_ccsim.hpp"
#include "ccsim/campaign/file_json.hpp"
#include "test_support.hpp"

namespace ccsim::test {

// A 0.3 s joint_pd run (scenarios/tests/smoke.yaml shortened): ~0.1 s of wall time.
inline std::filesystem::path writeShortBase(const TempDir& dir, const std::string& duration = "0.3") {
  return dir.write("short.yaml", "extends: " + sourcePath("scenarios/tests/smoke.yaml") + "\nsimulation: {duration_s: " +
                                     duration + "}\ntrajectory: {duration_s: " + duration + "}\n");
}

inline std::filesystem::path writeCampaign(const TempDir& dir, const std::string& name, const std::string& base,
                                           int runs, const std::string& extra = "") {
  return dir.write(name, "base: " + base + "\nruns: " + std::to_string(runs) + R"(
seed: 11
dispersions:
  controller.joint_pd.natural_frequency_radps: {uniform: {min: 3, max: 5}}
  system.base.mass_kg: {normal: {mean: 1, std: 0.05, truncate: [0.9, 1.1]}, relative: true}
  simulation.seed: per_run
criteria:
  - joints.max_tracking_error_deg < 0.5
  - contact.losses == 0
keep_worst: 1
)" + extra);
}

// results.csv without its timing columns (the last three: timing.real_time_factor, timing.wall_s, wall_s).
inline std::string csvWithoutTiming(const std::filesystem::path& csv) {
  std::istringstream in(readFile(csv));
  std::string line, out;
  while (std::getline(in, line)) {
    for (int i = 0; i < 3; ++i) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

// campaign.json without its "execution" object (wall-clock times, jobs, where it was merged from).
inline std::string jsonWithoutExecution(const std::filesystem::path& file) {
  const auto j = campaign::parseJson(readFile(file));
  auto copy = campaign::Json::object();
  for (const auto& [k, v] : j.members())
    if (k != "execution") copy.set(k, v);
  return copy.dump();
}

// summary.json without the two wall-clock lines.
inline std::string summaryWithoutTiming(const std::filesystem::path& file) {
  std::istringstream in(readFile(file));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_s\"") == std::string::npos && line.find("\"real_time_factor\"") == std::string::npos)
      out += line + "\n";
  return out;
}

inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace ccsim::test
