#pragma once
// `ccsim render RUN_DIR`: films a finished run again from its log.h5, without simulating (docs/outputs.md
// "Re-rendering a run"). With the run's own settings the frames, snapshots, video, Fig. 8 and plots are the run's,
// byte for byte; --set may change render.* and outputs.* (camera, resolution, panels, overlays, which outputs),
// --from/--to film a time window and --speed slows it down (or speeds it up).
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/log/run_log.hpp"
#include "ccsim/scenario/compose.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::replay {

// A request that cannot be filmed from the log: a key that would change the physics, a window outside the run.
class ReplayError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ReplayOptions {
  std::filesystem::path run_dir;
  std::filesystem::path out_dir;                    // empty: RUN_DIR-render beside it
  std::vector<scenario::Override> overrides;        // render.* and outputs.* only
  double from_s = 0;
  double to_s = std::numeric_limits<double>::infinity();  // clipped to the run's last frame
  double speed = 1;                                 // run seconds per film second; 0.25: 4x slow motion
  bool force = false;
  bool quiet = false;
};

struct ReplayResult {
  std::filesystem::path out_dir;
  long frames = 0;
  double wall_s = 0;
  bool exact = false;  // every frame is a logged state (no interpolation)
};

// The keys a replay may change (the others are the run's physics, controller or logging): render.*, outputs.* but
// outputs.telemetry_every_ticks, outputs.log and outputs.log_ticks.
bool replayMayChange(const std::string& key_path);
// The key path of a `--set key.path=value`.
std::string overrideKey(const scenario::Override& o);

// A log's sizes against the scenario stored in it (its dimension, the arm's joints, the wheels, the panel's nodes, a
// spatial run's target and slosh): a damaged or
// crafted log whose attributes disagree would draw a body with a link missing or index past its states. Throws
// log::LogError naming the file and the first mismatch.
void checkLogMatchesScenario(const log::RunLog& run, const scenario::Scenario& s, const std::filesystem::path& log_path);

// A logged run on a clock: what a frame at run time t shows (the ticks when logged, else the frames; interpolated
// between samples; the telemetry rows and the phase a frame at t had). `run` must outlive it.
class LogTimeline {
 public:
  explicit LogTimeline(const log::RunLog& run);  // throws log::LogError (no t_s column)
  struct Frame {
    plant::PlantState state;                 // a planar run's
    plant::SpatialPlantState spatial_state;  // a spatial run's
    std::size_t rows = 0;
    std::string phase;
    bool exact = false;  // a logged sample, not interpolated
  };
  Frame at(double t_s) const;

 private:
  const log::RunLog& run_;
  std::vector<const plant::PlantState*> samples_;                // a planar run's
  std::vector<const plant::SpatialPlantState*> spatial_samples_;  // a spatial run's
  std::vector<double> row_t_;
};

// Throws log::LogError (unreadable log), ReplayError, scenario::ScenarioError (a bad --set value), outputs::OutputDirError,
// render::RenderError, outputs::Interrupted; on any throw no output directory is left behind.
ReplayResult replayRun(const ReplayOptions& options);

}  // namespace ccsim::replay
