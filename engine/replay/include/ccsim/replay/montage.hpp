#pragma once
// `ccsim montage RUN_A RUN_B ...`: several finished runs in one film on one clock, side by side, and their force and
// error figures on shared axes, from their log.h5 files (docs/outputs.md "Several runs in one film").
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/scenario/compose.hpp"

namespace ccsim::replay {

struct MontageOptions {
  std::vector<std::filesystem::path> runs;     // 2 to 4 run directories
  std::vector<std::string> labels;             // empty: each run directory's name
  std::string layout;                          // 1x2 (columns x rows), 2x1, 2x2, ...; empty: 1xN for 2-3, 2x2 for 4
  std::filesystem::path out_dir;
  std::vector<scenario::Override> overrides;   // render.* and outputs.* of the film (and of every tile)
  bool force = false;
  bool quiet = false;
};

struct MontageResult {
  std::filesystem::path out_dir;
  long frames = 0;
  double wall_s = 0;
};

// Throws log::LogError, ReplayError (a bad layout, keys that change a run, runs that cannot share a clock),
// scenario::ScenarioError, outputs::OutputDirError, render::RenderError, outputs::Interrupted; leaves nothing behind on a throw.
MontageResult montageRuns(const MontageOptions& options);

}  // namespace ccsim::replay
