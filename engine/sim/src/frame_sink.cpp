#include "ccsim/sim/frame_sink.hpp"

#include "ccsim/modules/module.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

using MakeBackend = FrameBackend* (*)(const scenario::Scenario&, std::vector<std::string>, const fs::path&);

// The renderer module (ccsim_frames, built next to this library: CCSIM_FRAMES_MODULE is its path in the build tree),
// loaded once per process and never unloaded (OSMesa's teardown is left to process exit: docs/render.md).
const modules::Module<std::runtime_error>& framesModule() {
  static const modules::Module<std::runtime_error> m(CCSIM_FRAMES_MODULE, "renderer module");
  return m;
}

MakeBackend makeBackend() {
  static const MakeBackend make = framesModule().entry<MakeBackend>("ccsim_make_frame_backend");
  return make;
}

}  // namespace

void drawMontage(const MontageJob& job) {
  using Draw = void (*)(const MontageJob&);
  static const Draw draw = framesModule().entry<Draw>("ccsim_draw_montage");
  draw(job);
}

FrameSink::FrameSink(const scenario::Scenario& s, std::vector<std::string> telemetry_columns, fs::path data_dir,
                     bool render) {
  if (render) backend_.reset(makeBackend()(s, std::move(telemetry_columns), data_dir));
}

FrameSink::~FrameSink() = default;

void FrameSink::open(const fs::path& dir) {
  if (backend_) backend_->open(dir);
}

void FrameSink::record(const std::vector<double>& row) {
  if (backend_) backend_->record(row);
}

void FrameSink::frame(long k, const plant::PlantState& state, const FrameInfo& info) {
  if (backend_) backend_->frame(k, state, info);
}

void FrameSink::spatialFrame(long k, const plant::SpatialPlantState& state, const FrameInfo& info) {
  if (backend_) backend_->spatialFrame(k, state, info);
}

void FrameSink::pass(const plant::PlantState& state) {
  if (backend_) backend_->pass(state);
}

void FrameSink::spatialPass(const plant::SpatialPlantState& state) {
  if (backend_) backend_->spatialPass(state);
}

void FrameSink::finish() {
  if (backend_) backend_->finish();
}

scenario::Scenario spatialFilmScenario(const scenario::Scenario& s, bool quiet) {
  scenario::Scenario film = s;
  std::string dropped;
  if (!film.render.panels.empty()) dropped += " render.panels";
  if (film.outputs.plots) dropped += " outputs.plots";
  film.render.panels.clear();
  film.outputs.plots = false;
  if (!dropped.empty() && !quiet)
    std::fprintf(stderr, "ccsim: note: a spatial run's film has frames, snapshots, the video and Fig. 8; not (their "
                         "figures read the planar telemetry's columns):%s\n", dropped.c_str());
  return film;
}

}  // namespace ccsim::sim
