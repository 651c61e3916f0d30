#pragma once
// Composition of a scenario from files: `extends` chains and command-line overrides.
#include <string>
#include <vector>

#include "ccsim/scenario/tree.hpp"

namespace ccsim::scenario {

// One `--set key.path=value` from the command line. `value` is parsed as YAML (so lists work).
struct Override {
  std::string assignment;  // "controller.contact.f_d=2" as given
};

// Loads `path`, resolves its `extends:` chain (a path or a list of paths, each relative to the
// file that names it; later entries and the file itself win), then applies the overrides in order.
// Throws ScenarioError for: unreadable or missing file, YAML syntax error, include cycle,
// malformed extends or override.
Node composeScenario(const std::string& path, const std::vector<Override>& overrides);

// Applies one override to a tree. `index` is the 1-based position of the --set on the command line.
void applyOverride(Node& root, const Override& override_, int index);

}  // namespace ccsim::scenario
