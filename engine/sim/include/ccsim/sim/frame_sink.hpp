#pragma once
// Everything a run draws: frames of the state at t = k / fps, PNG snapshots, the video, and the
// overlays and figures built from the telemetry. The runner feeds it; it owns the renderer.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

// What a frame's caption says beyond the state itself.
struct FrameInfo {
  std::string controller;  // law name
  std::string phase;       // "free space", "contact", ...
};

class FrameSink {
 public:
  // With `render` true, starts the renderer: fails (render::RenderError) before any output exists.
  // Without, frame() only records what it would have drawn (for the replay log, when there is one).
  // `telemetry_columns` names the values of every record() row (the telemetry.csv header).
  FrameSink(const scenario::Scenario& s, std::vector<std::string> telemetry_columns, std::filesystem::path data_dir,
            bool render);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Opens the outputs (video, snapshots/) in the run's staging directory.
  void open(const std::filesystem::path& dir);
  // One telemetry row, in column order (for live plots and figures).
  void record(const std::vector<double>& row);
  // Frame k, the state at t = k / fps.
  void frame(long k, const plant::PlantState& state, const FrameInfo& info);
  // Closes the video and writes the figures.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ccsim::sim
