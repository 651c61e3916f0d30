#pragma once
// Everything a run draws: frames of the state at t = k / fps, PNG snapshots, the video, and the
// overlays and figures built from the telemetry. The runner feeds it; it owns the renderer.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/sim/frame_backend.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

class FrameSink {
 public:
  // With `render` true, loads the renderer module and starts the renderer: fails (render::RenderError, or
  // std::runtime_error when the module cannot be loaded) before any output exists. Without, every call does
  // nothing, and the renderer's libraries are never loaded.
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
  // Frame k of a spatial run, drawn in 3-D: the state at t = k / fps.
  void spatialFrame(long k, const plant::SpatialPlantState& state, const FrameInfo& info);
  // A state that is not drawn but is part of what later frames show (the EE path so far): a replay's frames before
  // its --from.
  void pass(const plant::PlantState& state);
  void spatialPass(const plant::SpatialPlantState& state);  // a spatial run's
  // Closes the video and writes the figures.
  void finish();

 private:
  std::unique_ptr<FrameBackend> backend_;  // null without rendering
};

// What a spatial run films (docs/render.md, "Spatial films"), the run's and a re-render's: the scenario with the live
// panels and plots/ switched off (their figures read the planar telemetry's columns), and a note on stderr, unless
// `quiet`, when the scenario asked for either.
scenario::Scenario spatialFilmScenario(const scenario::Scenario& s, bool quiet);

// Draws several runs into one film and its figures (the renderer module's ccsim_draw_montage; docs/outputs.md
// "Several runs in one film"). Throws render::RenderError, render::OutputError, std::runtime_error.
void drawMontage(const MontageJob& job);

}  // namespace ccsim::sim
