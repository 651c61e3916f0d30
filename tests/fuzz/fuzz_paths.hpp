#pragma once
// The scenario paths the fuzzer drives (tests/fuzz/path_fuzz.cpp, built as scenario_fuzz, inspect_fuzz and
// campaign_fuzz, urdf_fuzz) and the replay test (tests/fuzz/replay_test.cpp) replays: a scenario file through parse -> compose
// -> validate -> build with --set overrides taken from the input, a state file through `ccsim inspect --state`, and
// a campaign file through its reader (the base scenario, every dispersion's reach) and the first runs' inputs, and
// a URDF through the spatial chaser's reader.
// Every input must end in success or a ScenarioError; anything else is a finding.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "ccsim/campaign/campaign.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/tree.hpp"
#include "ccsim/inspect/inspect.hpp"

namespace ccsim::fuzz {

enum class Outcome { Ok, ScenarioError, Other };

struct Result {
  Outcome outcome = Outcome::Ok;
  std::string what;  // the exception's message, for Other and ScenarioError
};

// A private copy of scenarios/ (the tree, and every file again flat in scenarios/fuzz/, where the input is written),
// so that an input's `extends: common.yaml` or `extends: ../demo/approach_joint_pd.yaml` reaches real files.
inline const std::filesystem::path& workDir(const std::string& source_dir) {
  static const std::filesystem::path dir = [&] {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("ccsim-fuzz-" + std::to_string(::getpid()));
    const fs::path d = root / "scenarios" / "fuzz";
    fs::create_directories(d);
    std::error_code ec;
    const fs::path src = fs::path(source_dir) / "scenarios";
    fs::copy(src, root / "scenarios", fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    for (const auto& e : fs::recursive_directory_iterator(src, ec))
      if (e.path().extension() == ".yaml") fs::copy_file(e.path(), d / e.path().filename(), fs::copy_options::overwrite_existing, ec);
    return d;
  }();
  // Removes the copy when the process ends.
  static const struct Cleanup {
    std::filesystem::path root;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(root, ec);
    }
  } cleanup{dir.parent_path().parent_path()};
  return dir;
}

inline std::string writeInput(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file.string();
}

// Overrides come from the input's lines that start with "#set " (a YAML comment, so the file parses the same):
// "#set controller.contact.f_d=2" -> --set controller.contact.f_d=2. At most 4.
inline std::vector<scenario::Override> overridesOf(std::string_view bytes) {
  std::vector<scenario::Override> out;
  std::size_t pos = 0;
  while (pos < bytes.size() && out.size() < 4) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view line = bytes.substr(pos, end - pos);
    if (line.substr(0, 5) == "#set ") out.push_back({std::string(line.substr(5))});
    pos = end + 1;
  }
  return out;
}

template <class F>
Result classify(F&& f) {
  try {
    f();
    return {};
  } catch (const scenario::ScenarioError& e) {
    return {Outcome::ScenarioError, e.what()};
  } catch (const std::exception& e) {
    return {Outcome::Other, std::string("std::exception: ") + e.what()};
  } catch (...) {
    return {Outcome::Other, "unknown exception"};
  }
}

// The scenario path: the input is a scenario file; its "#set " lines are --set overrides.
inline Result runScenario(std::string_view bytes, const std::string& source_dir) {
  const std::string path = writeInput(workDir(source_dir) / "input.yaml", bytes);
  const auto overrides = overridesOf(bytes);
  return classify([&] { (void)scenario::loadScenario(path, overrides); });
}

// The inspect path: the input is the state file; its first byte picks the scenario (even: the spatial
// scenarios/tests/table1_spatial.yaml, odd, as '{': the planar scenarios/demo/approach_joint_pd.yaml).
inline Result runInspect(std::string_view bytes, const std::string& source_dir) {
  static const scenario::Scenario planar =
      scenario::loadScenario(source_dir + "/scenarios/demo/approach_joint_pd.yaml").scenario;
  static const scenario::Scenario spatial =
      scenario::loadScenario(source_dir + "/scenarios/tests/table1_spatial.yaml").scenario;
  const bool use_spatial = !bytes.empty() && (static_cast<unsigned char>(bytes[0]) & 1u) == 0;
  const std::string path = writeInput(workDir(source_dir) / "state.json", bytes);
  return classify([&] { (void)inspect::inspectState(use_spatial ? spatial : planar, path); });
}

// The campaign path: the input is a campaign file in the copy of scenarios/ (so that `base: robust_nonideal.yaml` and
// `base: ../capture/robust_nonideal.yaml` reach real scenarios); then runs 0 to 2 are drawn and validated, as
// `sweep --check` does for each run.
inline Result runCampaign(std::string_view bytes, const std::string& source_dir) {
  const std::string path = writeInput(workDir(source_dir) / "campaign.yaml", bytes);
  return classify([&] {
    const campaign::Campaign c = campaign::loadCampaign(path);
    (void)campaign::valueColumns(c);
    for (long k = 0; k < std::min<long>(c.runs, 3); ++k) (void)campaign::runInputs(c, k);
  });
}

// The URDF path: the input is the chaser's URDF file of a fixed spatial scenario (the 7-joint chaser's wheel and EE
// names, as scenarios/spatial/urdf_7joint.yaml), read through liburdfdom and ccsim's conversion.
inline Result runUrdf(std::string_view bytes, const std::string& source_dir) {
  const std::filesystem::path dir = workDir(source_dir);
  static const std::string scenario = writeInput(
      dir / "urdf_input.yaml",
      "extends: ../demo/approach_joint_pd.yaml\n"
      "system: {dimension: spatial, spatial: {urdf: {file: input.urdf, wheels: [rw1, rw2, rw3, rw4], ee_link: link7}}}\n");
  writeInput(dir / "input.urdf", bytes);
  return classify([&] { (void)scenario::loadScenario(scenario); });
}

}  // namespace ccsim::fuzz
