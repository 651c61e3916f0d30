#pragma once
// What FrameSink hands a run's frames to when the run renders: the renderer side, built as the ccsim_frames
// module (engine/sim/src/frame_drawer.cpp) and loaded on first use, so that nothing else maps the renderer's
// libraries. Internal to engine/sim.
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"

namespace ccsim::sim {

// What a frame's caption says beyond the state itself.
struct FrameInfo {
  std::string controller;  // law name
  std::string phase;       // "free space", "contact", ...
  int time_decimals = 2;   // of the caption's time (a slow-motion replay needs more to tell frames apart)
};

class FrameBackend {
 public:
  virtual ~FrameBackend() = default;
  virtual void open(const std::filesystem::path& dir) = 0;
  virtual void record(const std::vector<double>& row) = 0;
  virtual void frame(long k, const plant::PlantState& state, const FrameInfo& info) = 0;
  // A frame that is not drawn (before a replay's --from): only what later frames show of the past (the EE path).
  virtual void pass(const plant::PlantState& state) = 0;
  virtual void finish() = 0;
};

}  // namespace ccsim::sim
