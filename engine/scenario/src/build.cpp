// buildScenario: the typed Scenario from a validated, defaults-filled tree, section by section (build_system.cpp,
// build_controller.cpp, build_outputs.cpp), every problem the schema cannot see collected before one ScenarioError.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "build_common.hpp"

namespace ccsim::scenario {

Scenario buildScenario(const Node& root, const std::string& source_path) {
  std::vector<std::string> errors;
  Scenario s;
  s.source_path = source_path;
  s.name = std::filesystem::path(source_path).stem().string();
  if (const Node* name = root.find("name")) {
    const std::string& v = name->scalar;
    const bool safe = !v.empty() && v.size() <= 100 && v != "." && v != ".." &&
                      std::all_of(v.begin(), v.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
                      });
    if (safe)
      s.name = v;
    else
      errors.push_back(diagnostic(name->origin, "name",
                                  "\"" + v + "\" is not a run name: 1 to 100 letters, digits, '.', '_' or '-' (it names "
                                  "the output directory), not . or .."));
  }
  build::buildSimulation(root, s, errors);
  build::buildSystem(root, s, errors);
  build::buildController(root, s);
  build::buildSensorsAndConditions(root, s);
  build::buildTrajectory(root, s);
  build::buildRender(root, s, errors);
  build::buildMetrics(root, s);
  build::buildOutputs(root, s, errors);
  build::checkAcrossSections(root, s, errors);
  if (!errors.empty()) throw ScenarioError(errors);
  return s;
}

}  // namespace ccsim::scenario
