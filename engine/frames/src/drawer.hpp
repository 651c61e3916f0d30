#pragma once
// Internal to the ccsim_frames module: the Drawer that turns a run's states and telemetry into frames, snapshots,
// the video, Fig. 8 and plots/, shared by the run's frame backend (frame_drawer.cpp), Fig. 8 (fig8.cpp) and the
// montage (montage_draw.cpp). Nothing outside the module includes it.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ccsim/render/image_io.hpp"
#include "ccsim/render/ordered_worker.hpp"
#include "ccsim/render/renderer.hpp"
#include "ccsim/sim/frame_backend.hpp"
#include "ccsim/figures/plots.hpp"
#include "ccsim/scene/spatial_scene.hpp"

namespace ccsim::frames {
using figures::TelemetryStore;
using sim::FrameInfo;
using sim::MontageJob;
using figures::Figure;

constexpr double kPathZ_m = 0.2;  // the EE path is drawn above every body (top-down views)
constexpr std::array<float, 4> kPathRgba{1.0f, 0.85f, 0.25f, 0.95f};
constexpr std::array<float, 3> kPaperRgb{1.0f, 1.0f, 1.0f};
constexpr std::size_t kLivePanelPoints = 1000;  // at most this many buckets (two points each) per live series
constexpr std::size_t kQueuedFrames = 2;        // scenes built ahead of the render thread

// Writes `text` to `path` whole, or throws render::OutputError naming it.
void writeText(const std::filesystem::path& path, const std::string& text);

// snapshots/frame_NNNNNN.png (outputs.snapshot_names: frame), or t_SSS.sss.png with the frame's time (time).
std::string snapshotName(const scenario::Scenario& s, long k, double t_s, int decimals);
// The video of a film of `s`: its size and frame rate, outputs.video_crf, _preset and _threads.
render::VideoConfig videoConfig(const scenario::Scenario& s);

// "t = SSS.ss s", with `decimals` decimals.
std::string fmtTime(double t, int decimals = 2);

// The run's thread builds each frame's scene (state, caption, path, live panels copied from the telemetry)
// and hands it to a render thread, which draws it, writes its snapshot and passes it to the video encoder
// (itself a thread): simulation, rendering and encoding overlap. The queue is bounded and frames are drawn
// in order, so the outputs are the same bytes as drawing in the run's thread.
struct FrameJob {
  long k = 0;
  render::SceneSnapshot scene;
  bool snapshot = false;
  std::string snapshot_name;  // its file name under snapshots/
};

struct Drawer {
  const scenario::Scenario& s;
  std::vector<std::string> columns;
  std::filesystem::path data_dir;
  std::optional<render::Renderer> renderer;
  std::filesystem::path dir;
  std::unique_ptr<render::VideoWriter> video;
  TelemetryStore store;
  std::set<long> snapshot_frames;             // from outputs.snapshot_times_s
  std::vector<std::array<double, 3>> ee_path;  // one point per frame
  std::vector<plant::PlantState> states;       // one per frame, for fig8 (kept only when fig8 is on)
  std::vector<plant::SpatialPlantState> spatial_states;  // a spatial run's, the same
  std::string controller;
  std::size_t live_stride = 1;

  // The render thread, from open() on. The last member, so destroyed first: without finish() (the run failed), what
  // is queued is dropped and the frame being drawn completes before anything it uses goes.
  std::unique_ptr<render::OrderedWorker<FrameJob>> render_thread;

  Drawer(const scenario::Scenario& sc, std::vector<std::string> cols, const std::filesystem::path& dd);

  void startRenderThread();
  void draw(const FrameJob& job);
  void enqueue(FrameJob job);

  // The scenario's renderer; `frames` adds what only the frames need (anti-aliasing, the scenario's meshes),
  // not the standalone figures.
  static render::RendererConfig config(const scenario::Scenario& sc, const std::filesystem::path& data_dir, bool frames);
  // The standalone figures' renderer (plots/): outputs.plot_size_px, its font size from the image size.
  static render::RendererConfig plotConfig(const scenario::Scenario& sc, const std::filesystem::path& data_dir);
  // Start-up failures name the scenario key or data folder behind the resolved path in the message.
  static void start(std::optional<render::Renderer>& r, const render::RendererConfig& rc,
                    const std::filesystem::path& data_dir);
  static double expectedRows(const scenario::Scenario& sc);
  // The columns the live panels, the figures, the caption and Fig. 8 read: the store keeps only these.
  static std::vector<std::string> plotted(const scenario::Scenario& sc, const std::vector<std::string>& cols);

  std::vector<plot::Panel> livePanels(double t_s) const;
  std::string phaseText(const FrameInfo& info) const;
  std::vector<std::string> caption(double t_s, const FrameInfo& info, const std::string& title) const;
  void addPath(render::SceneSnapshot& scene) const;

  // Frame k's scene: the state, the caption (`title` instead of the version and name when given), the EE path so far,
  // the live panels.
  render::SceneSnapshot scene(const plant::PlantState& st, const FrameInfo& info, const std::string& title = "");
  // A spatial run's frame (scene::buildSpatialScene): the bodies in 3-D, the caption (`title` as scene's), the EE path
  // in 3-D.
  render::SceneSnapshot spatialScene(const plant::SpatialPlantState& st, const FrameInfo& info,
                                     const std::string& title = "");
  std::optional<scene::SpatialGeometry> spatial_geometry;  // the bodies' sizes, from the first spatial frame on

  // Fig. 8 (fig8.cpp): its camera and fig8.png, of a planar or a spatial run.
  render::Camera fig8Camera() const;
  void writeFig8();
  // Its panels' times: outputs.fig8.panel_times_s, or from the telemetry (figures::fig8Times, and for a capture run
  // (d), captured); `never_touched` when the run never touched its target.
  std::vector<double> fig8PanelTimes(bool& never_touched) const;
  // `part` copied into `fig` with its top-left corner at (x0, y0), clipped at fig's right and bottom edges (Fig. 8's
  // panels, a montage's tiles).
  static void placePanel(render::Image& fig, const render::Image& part, int x0, int y0);

  // plots/ in outputs.plot_format.
  void writePlots();
};

// plots/'s files of `figures` in s.outputs.plot_format: PNG (drawn at outputs.plot_size_px), SVG and PDF.
void writeFigures(const std::filesystem::path& plots_dir, const std::vector<Figure>& figures,
                  const scenario::Scenario& s, const std::filesystem::path& data_dir);

// `ccsim montage`'s film and figures (montage_draw.cpp).
void drawMontage(const MontageJob& job);

}  // namespace ccsim::frames
