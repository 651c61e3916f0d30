#pragma once
// The fixed-step simulation loop and everything a run writes.
//
// Order of a tick k (t = k·step): on manipulator ticks the sensors sample the true state, the
// controller computes a command (the wheel torque only on spacecraft ticks, held otherwise), the
// plant holds it; then the plant steps. Frames are the state at t = j / fps exactly, interpolated
// between the two plant steps around it, so rendering never changes the physics.
#include <filesystem>
#include <string>

#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

struct RunOptions {
  std::filesystem::path out_dir;
  bool force = false;      // replace an existing output directory
  bool render = true;      // false: --no-render (no frames, no video, no snapshots)
  bool quiet = false;      // no progress on stderr
};

struct RunResult {
  std::filesystem::path out_dir;
  long steps = 0;
  long frames = 0;
  double wall_s = 0;
};

// Throws outputs::OutputDirError (exists, unwritable), plant::DivergenceError, render::RenderError,
// render::OutputError or std::runtime_error; on any throw no output directory is left behind.
RunResult runScenario(const scenario::LoadedScenario& loaded, const RunOptions& options);

// Where shaders/ and assets/ live: $CCSIM_DATA_DIR if set, else the source tree ccsim was built from.
std::filesystem::path dataDir();

}  // namespace ccsim::sim
