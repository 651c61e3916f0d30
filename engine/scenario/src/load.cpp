// Loading a scenario: composed (extends, overrides), validated with its defaults filled in, built; and an effective
// scenario's text read back (a run's scenario.yaml, log.h5's copy).
#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/schema.hpp"
#include "scalars.hpp"

namespace ccsim::scenario {

namespace {

LoadedScenario finishLoading(Node root, const std::string& path, const LoadOptions& options,
                             const std::string& source_path) {
  std::vector<std::string> render_files;
  auto errors = validateAndFillDefaults(root, path, &render_files);
  const Node* render = root.find("render");
  const Node* enabled = render ? render->find("enabled") : nullptr;
  const bool renders = options.rendering && !(enabled && enabled->isScalar() && parseBool(enabled->scalar) == false);
  if (renders) errors.insert(errors.end(), render_files.begin(), render_files.end());
  if (!errors.empty()) throw ScenarioError(errors);
  LoadedScenario loaded;
  loaded.scenario = buildScenario(root, source_path);
  // The effective scenario records the run's name first, so that re-running a run's scenario.yaml keeps it.
  if (root.find("name") == nullptr) {
    Node name;
    name.kind = Node::Kind::Scalar;
    name.scalar = loaded.scenario.name;
    name.quoted = true;
    name.origin = name.key_origin = root.origin;
    root.entries.insert(root.entries.begin(), {"name", std::move(name)});
  }
  loaded.effective = std::move(root);
  return loaded;
}

}  // namespace

LoadedScenario loadScenario(const std::string& path, const std::vector<Override>& overrides,
                            const LoadOptions& options) {
  return finishLoading(composeScenario(path, overrides), path, options, path);
}

LoadedScenario loadScenarioText(const std::string& text, const std::string& label, const std::string& source_path,
                                const std::vector<Override>& overrides, const LoadOptions& options) {
  Node root = parseYaml(text, label);
  upgradeEffective(root);
  int index = 1;
  for (const auto& o : overrides) applyOverride(root, o, index++);
  return finishLoading(std::move(root), label, options, source_path);
}

}  // namespace ccsim::scenario
