#pragma once
// What FrameSink hands a run's frames to when the run renders: the renderer side, built as the ccsim_frames
// module (engine/sim/src/frame_drawer.cpp) and loaded on first use, so that nothing else maps the renderer's
// libraries. Internal to engine/sim.
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

// What a frame's caption says beyond the state itself.
struct FrameInfo {
  std::string controller;  // law name
  std::string phase;       // "free space", "contact", ...
  int time_decimals = 2;   // of the caption's time (a slow-motion replay needs more to tell frames apart)
  // The run's frame index this frame's snapshot is selected (outputs.snapshot_*) and named by; -1: the film's own, k
  // (a run, and a re-render whose frames are not the run's: another clock, or a window between two run frames).
  long snapshot_index = -1;
};

class FrameBackend {
 public:
  virtual ~FrameBackend() = default;
  virtual void open(const std::filesystem::path& dir) = 0;
  virtual void record(const std::vector<double>& row) = 0;
  virtual void frame(long k, const plant::PlantState& state, const FrameInfo& info) = 0;
  // A spatial run's frame k (docs/render.md, "Spatial films").
  virtual void spatialFrame(long k, const plant::SpatialPlantState& state, const FrameInfo& info) = 0;
  // A frame that is not drawn (before a replay's --from): only what later frames show of the past (the EE path).
  virtual void pass(const plant::PlantState& state) = 0;
  virtual void spatialPass(const plant::SpatialPlantState& state) = 0;  // a spatial run's
  virtual void finish() = 0;
};

// Several runs in one film (`ccsim montage`, engine/replay/src/montage.cpp builds the timeline, the module draws it):
// tile i is drawn with its run's scenario at the tile's size, from states[j] (a spatial run's: spatial_states[j]) at
// film frame j, with the telemetry rows rows[j] its live panels have seen. The runs of one montage are all planar or
// all spatial.
struct MontageTile {
  scenario::Scenario scenario;
  std::string label;                         // the run's name on its tile and in the figures' legends
  std::string controller;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> telemetry;
  bool spatial = false;                      // a spatial run's tile: spatial_states, not states
  std::vector<plant::PlantState> states;     // one a film frame (a planar run's)
  std::vector<plant::SpatialPlantState> spatial_states;  // one a film frame (a spatial run's)
  std::vector<std::size_t> rows;
  std::vector<std::string> phases;
  std::vector<bool> ended;                   // the run had ended at that frame: its last state, held
  std::size_t frames() const { return spatial ? spatial_states.size() : states.size(); }
  double t_s(std::size_t j) const { return spatial ? spatial_states[j].t_s : states[j].t_s; }
};
struct MontageJob {
  scenario::Scenario film;   // the film's size, fps and outputs (video, snapshots, plots): the first run's, with --set
  int cols = 1, rows = 1;
  bool overlay = false;      // one picture: the first run drawn as it is, the others' bodies and paths ghosted over it
  std::vector<MontageTile> tiles;
  std::filesystem::path dir;
  std::filesystem::path data_dir;
};

}  // namespace ccsim::sim
