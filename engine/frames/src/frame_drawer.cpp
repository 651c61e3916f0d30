// The renderer side of FrameSink, built as a module (ccsim_frames) that FrameSink loads when a run renders: a run
// without frames, and every other ccsim command, never maps OSMesa, LLVM, FFmpeg or assimp (docs/render.md).
// The Drawer (drawer.hpp) makes the frames; Fig. 8 is in fig8.cpp, the montage in montage_draw.cpp.
#include "ccsim/sim/frame_backend.hpp"

#include <memory>

#include "ccsim/scene/spatial_scene.hpp"
#include "drawer.hpp"

namespace ccsim::frames {
namespace fs = std::filesystem;
namespace {

using sim::FrameBackend;
using sim::FrameInfo;

class DrawerBackend final : public FrameBackend {
 public:
  DrawerBackend(const scenario::Scenario& s, std::vector<std::string> columns, const fs::path& data_dir)
      : drawer_(std::make_unique<Drawer>(s, std::move(columns), data_dir)) {}
  void open(const fs::path& dir) override;
  void record(const std::vector<double>& row) override;
  void frame(long k, const plant::PlantState& state, const FrameInfo& info) override;
  void spatialFrame(long k, const plant::SpatialPlantState& state, const FrameInfo& info) override;
  void pass(const plant::PlantState& state) override;
  void spatialPass(const plant::SpatialPlantState& state) override;
  void finish() override;

 private:
  std::unique_ptr<Drawer> drawer_;
};

void DrawerBackend::open(const fs::path& dir) {
  drawer_->dir = dir;
  const auto& s = drawer_->s;
  if (s.outputs.snapshot_every_frames > 0 || !s.outputs.snapshot_times_s.empty())
    fs::create_directories(dir / "snapshots");
  if (s.outputs.plots) fs::create_directories(dir / "plots");
  if (s.outputs.video) drawer_->video = std::make_unique<render::VideoWriter>((dir / "video.mp4").string(), videoConfig(s));
  drawer_->startRenderThread();
}

void DrawerBackend::record(const std::vector<double>& row) {
  drawer_->store.add(row);
}


// Frame k's scene to the render thread, with its snapshot when outputs.snapshot_* selects it.
void enqueueFrame(Drawer& m, long k, render::SceneSnapshot scene, double t_s, const FrameInfo& info) {
  const auto& s = m.s;
  const long index = info.snapshot_index >= 0 ? info.snapshot_index : k;
  const bool every = s.outputs.snapshot_every_frames > 0 && index % s.outputs.snapshot_every_frames == 0;
  const bool snapshot = every || m.snapshot_frames.count(index) > 0;
  m.enqueue(FrameJob{k, std::move(scene), snapshot, snapshot ? snapshotName(s, index, t_s, info.time_decimals) : ""});
}

void DrawerBackend::frame(long k, const plant::PlantState& st, const FrameInfo& info) {
  enqueueFrame(*drawer_, k, drawer_->scene(st, info), st.t_s, info);
}

void DrawerBackend::spatialFrame(long k, const plant::SpatialPlantState& st, const FrameInfo& info) {
  enqueueFrame(*drawer_, k, drawer_->spatialScene(st, info), st.t_s, info);
}

void DrawerBackend::pass(const plant::PlantState& st) {
  drawer_->ee_path.push_back({st.ee.position_m[0], st.ee.position_m[1], kPathZ_m});
}

void DrawerBackend::spatialPass(const plant::SpatialPlantState& st) { drawer_->ee_path.push_back(st.ee.position_m); }

void DrawerBackend::finish() {
  auto& m = *drawer_;
  if (m.render_thread) m.render_thread->finish();  // draws what is queued; rethrows a drawing failure
  if (m.video) m.video->finish();
  if (m.s.outputs.fig8.enabled) m.writeFig8();
  if (m.s.outputs.plots) m.writePlots();
}

}  // namespace
}  // namespace ccsim::frames

// The module's one entry point (FrameSink looks it up by this name): starts the renderer, which throws
// render::RenderError before any output exists.
extern "C" __attribute__((visibility("default"))) ccsim::sim::FrameBackend* ccsim_make_frame_backend(
    const ccsim::scenario::Scenario& s, std::vector<std::string> columns, const std::filesystem::path& data_dir) {
  return new ccsim::frames::DrawerBackend(s, std::move(columns), data_dir);
}
