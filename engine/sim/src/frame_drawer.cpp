// The renderer side of FrameSink, built as a module (ccsim_frames) that FrameSink loads when a run renders: a run
// without frames, and every other ccsim command, never maps OSMesa, LLVM, FFmpeg or assimp (docs/render.md).
#include "ccsim/sim/frame_backend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "ccsim/render/image_io.hpp"
#include "ccsim/render/ordered_worker.hpp"
#include "ccsim/render/renderer.hpp"
#include "ccsim/sim/plots.hpp"
#include "ccsim/sim/scene_builder.hpp"
#include "ccsim/version.hpp"
#include "ccsim/sim/plot_svg.hpp"

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

constexpr double kPathZ_m = 0.2;  // the EE path is drawn above every body (top-down views)
constexpr std::array<float, 4> kPathRgba{1.0f, 0.85f, 0.25f, 0.95f};
constexpr std::array<float, 3> kPaperRgb{1.0f, 1.0f, 1.0f};
constexpr std::size_t kLivePanelPoints = 1000;  // at most this many buckets (two points each) per live series
constexpr std::size_t kQueuedFrames = 2;        // scenes built ahead of the render thread

// Horizontal concatenation with a `gap_px` white gutter (Fig. 8's three panels).
render::Image hconcat(const std::vector<render::Image>& parts, int gap_px) {
  render::Image out;
  out.height = parts.empty() ? 0 : parts.front().height;
  for (const auto& p : parts) out.width += p.width;
  out.width += gap_px * static_cast<int>(parts.size() > 0 ? parts.size() - 1 : 0);
  out.rgba.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4, 255);
  int x0 = 0;
  for (const auto& p : parts) {
    for (int y = 0; y < p.height && y < out.height; ++y)
      std::memcpy(&out.rgba[(static_cast<std::size_t>(y) * out.width + x0) * 4], &p.rgba[static_cast<std::size_t>(y) * p.width * 4],
                  static_cast<std::size_t>(p.width) * 4);
    x0 += p.width + gap_px;
  }
  return out;
}

// Run i's colour in a montage's figures (Okabe-Ito).
std::array<float, 4> montagePalette(std::size_t i) {
  static constexpr std::array<std::array<float, 4>, 6> kRuns{{{0.00f, 0.45f, 0.70f, 1}, {0.84f, 0.37f, 0.00f, 1},
                                                              {0.00f, 0.62f, 0.45f, 1}, {0.80f, 0.47f, 0.65f, 1},
                                                              {0.34f, 0.71f, 0.91f, 1}, {0.90f, 0.62f, 0.00f, 1}}};
  return kRuns[i % kRuns.size()];
}

void writeSvg(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f == nullptr || std::fclose(f) != 0 || !ok) throw render::OutputError("cannot write " + path.string());
}

// snapshots/frame_NNNNNN.png (outputs.snapshot_names: frame), or t_SSS.sss.png with the frame's time, zero-padded to
// three integer digits and with at least 3 decimals (time), so that names sort by time and tell frames apart.
std::string snapshotName(const scenario::Scenario& s, long k, double t_s, int decimals) {
  char name[64];
  if (s.outputs.snapshot_names == "time") {
    const int d = std::max(3, decimals);
    std::snprintf(name, sizeof name, "t_%0*.*fs.png", d + 4, d, t_s);
  } else {
    std::snprintf(name, sizeof name, "frame_%06ld.png", k);
  }
  return name;
}

std::string fmtTime(double t, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %*.*f s", decimals + 4, decimals, t);
  return buf;
}

}  // namespace

namespace {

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
  fs::path data_dir;
  std::optional<render::Renderer> renderer;
  fs::path dir;
  std::unique_ptr<render::VideoWriter> video;
  TelemetryStore store;
  std::set<long> snapshot_frames;             // from outputs.snapshot_times_s
  std::vector<std::array<double, 3>> ee_path;  // one point per frame
  std::vector<plant::PlantState> states;       // one per frame, for fig8 (kept only when fig8 is on)
  std::string controller;
  std::size_t live_stride = 1;

  // The render thread, from open() on. The last member, so destroyed first: without finish() (the run failed), what
  // is queued is dropped and the frame being drawn completes before anything it uses goes.
  std::unique_ptr<render::OrderedWorker<FrameJob>> drawer;

  void startDrawer() {
    renderer->release();  // bound next on the render thread; released there again at its end, for the figures
    drawer = std::make_unique<render::OrderedWorker<FrameJob>>(
        kQueuedFrames, [this](FrameJob& job) { draw(job); }, [this] { renderer->release(); });
  }

  void draw(const FrameJob& job) {
    const render::Image& img = renderer->render(job.scene);
    if (job.snapshot) {
      render::writePng((dir / "snapshots" / job.snapshot_name).string(), img);
    }
    if (video) video->addFrame(img);
  }

  void enqueue(FrameJob job) {
    try {
      drawer->push(std::move(job));
    } catch (const std::logic_error&) {
      throw render::RenderError("frame after the frame sink finished");
    }
  }


  // The scenario's renderer; `frames` adds what only the frames need (anti-aliasing, the scenario's meshes),
  // not the standalone figures.
  static render::RendererConfig config(const scenario::Scenario& sc, const fs::path& data_dir, bool frames) {
    render::RendererConfig rc;
    rc.width = sc.render.width;
    rc.height = sc.render.height;
    // llvmpipe has 4x MSAA only (a request for 2 gives 4: docs/render.md).
    rc.msaa_samples = frames && sc.render.antialiasing == "msaa" ? 4 : 0;
    rc.fxaa = frames && sc.render.antialiasing == "fxaa";
    rc.fps = sc.render.fps;
    rc.shader_dir = (data_dir / "shaders").string();
    rc.mesh_dir = (data_dir / "assets" / "meshes").string();
    rc.font_path = sc.render.font_path;
    rc.font_size_px = static_cast<float>(sc.render.font_size_px);
    if (sc.render.theme == "publication") {  // a frame that goes on a slide or into a paper as it is
      rc.background_rgb = {0.97f, 0.97f, 0.98f};
      rc.table_rgb = {0.90f, 0.91f, 0.92f};
      rc.grid_strength = 0.05f;
      rc.table_shadow_strength = 0.35f;
      rc.font_size_px = std::max(10.0f, std::round(static_cast<float>(sc.render.font_size_px * sc.render.height / 720.0)));
    }
    for (const auto* m : {&sc.render.base_mesh, &sc.render.target_mesh})
      if (frames && !m->path.empty()) rc.preload_meshes.emplace_back(m->where, m->path);
    return rc;
  }

  // The standalone figures' renderer (plots/): outputs.plot_size_px, its font size from the image size.
  static render::RendererConfig plotConfig(const scenario::Scenario& sc, const fs::path& data_dir) {
    render::RendererConfig rc = config(sc, data_dir, false);
    rc.width = sc.outputs.plot_size_px[0];
    rc.height = sc.outputs.plot_size_px[1];
    rc.font_size_px = std::clamp(std::round(static_cast<float>(std::min(rc.width, static_cast<int>(rc.height * 1.6))) / 64.0f),
                                 11.0f, 48.0f);
    return rc;
  }

  // Start-up failures name the scenario key or data folder behind the resolved path in the message.
  static void start(std::optional<render::Renderer>& r, const render::RendererConfig& rc, const fs::path& data_dir) {
    try {
      r.emplace(rc);
    } catch (const render::RenderError& e) {
      throw render::RenderError(std::string("renderer start-up failed (render.font = ") + rc.font_path +
                                "; shaders in " + rc.shader_dir + ", meshes in " + rc.mesh_dir +
                                ", from CCSIM_DATA_DIR or the source tree " + data_dir.string() + "): " + e.what());
    }
  }

  static double expectedRows(const scenario::Scenario& sc) {
    const double row_period_s = sc.outputs.telemetry_every_ticks / sc.controller.manipulator_rate_hz;
    return sc.simulation.duration_s / row_period_s;
  }

  // The columns the live panels, the figures, the caption and Fig. 8 read: the store keeps only these.
  static std::vector<std::string> plotted(const scenario::Scenario& sc, const std::vector<std::string>& cols) {
    std::vector<std::string> kinds = sc.outputs.plots ? figureKinds() : std::vector<std::string>{};
    for (const auto& p : sc.render.panels) kinds.push_back(p.plot);
    return plotColumns(cols, kinds);
  }

  Drawer(const scenario::Scenario& sc, std::vector<std::string> cols, const fs::path& dd)
      : s(sc),
        columns(std::move(cols)),
        data_dir(dd),
        // Reserved up front (untouched pages cost no memory) up to 2^22 rows; a longer run grows the columns.
        store(columns, plotted(sc, columns), static_cast<std::size_t>(std::min(std::ceil(expectedRows(sc)) + 1, 4194304.0))) {
    start(renderer, config(sc, data_dir, true), data_dir);
    for (double t : sc.outputs.snapshot_times_s) snapshot_frames.insert(std::lround(t * sc.render.fps));
    live_stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(expectedRows(sc) / kLivePanelPoints)));
  }

  std::vector<render::PlotPanel> livePanels(double t_s) const {
    std::vector<render::PlotPanel> out;
    const auto W = static_cast<float>(s.render.width), H = static_cast<float>(s.render.height);
    for (const auto& spec : s.render.panels) {
      PanelOptions o;
      o.t_end_s = t_s;
      o.window_s = spec.window_s;
      o.stride = live_stride;
      if (s.render.theme == "publication") o.theme = render::PlotTheme::Light;
      render::PlotPanel p = makePanel(spec.plot, store, o);
      p.x_px = std::round(static_cast<float>(spec.rect[0]) * W);
      p.y_px = std::round(static_cast<float>(spec.rect[1]) * H);
      p.width_px = std::round(static_cast<float>(spec.rect[2]) * W);
      p.height_px = std::round(static_cast<float>(spec.rect[3]) * H);
      p.font_scale = 0.85f;
      if (spec.window_s <= 0) {  // the whole run's time axis from the start: the curve grows into it
        p.x_min = 0;
        p.x_max = s.simulation.duration_s;
      }
      p.cursor_x = t_s;
      out.push_back(std::move(p));
    }
    return out;
  }

  std::string phaseText(const FrameInfo& info) const {
    if (store.rows() == 0) return info.phase;
    const double phase = store.last("phase", NAN);
    // 0 free space, 1 contact; ccc_robust also 2 grasping, 3 captured, 4 missed (docs/outputs.md).
    if (std::isfinite(phase)) {
      static const char* const kNames[] = {"free space", "contact", "grasping", "captured", "missed"};
      const long k = std::lround(phase);
      return kNames[k < 0 ? 0 : (k > 4 ? 4 : k)];
    }
    if (store.last("contact_force_N", 0.0) > 0.0) return "contact";
    return info.phase;
  }

  // Top-down, framing the chaser's and target's start and the whole EE path (like the paper's photos).
  render::Camera fig8Camera() const {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    auto grow = [&](double x, double y, double r) {
      lo[0] = std::min(lo[0], x - r);
      lo[1] = std::min(lo[1], y - r);
      hi[0] = std::max(hi[0], x + r);
      hi[1] = std::max(hi[1], y + r);
    };
    for (const auto& st : {states.front(), states.back()}) {
      grow(st.base.position_m[0], st.base.position_m[1], 0.75 * std::hypot(s.system.base.size_m[0], s.system.base.size_m[1]));
      grow(st.target.position_m[0], st.target.position_m[1],
           0.75 * std::hypot(s.system.target.size_m[0], s.system.target.size_m[1]));
    }
    for (const auto& p : ee_path) grow(p[0], p[1], 0.1);
    render::Camera cam;
    cam.fov_y_deg = s.render.camera.fov_y_deg;
    const double aspect = static_cast<double>(s.render.width) / s.render.height;
    const double half_h = 0.5 * std::max(hi[1] - lo[1], (hi[0] - lo[0]) / aspect) + 0.1;
    const double dist = half_h / std::tan(cam.fov_y_deg * M_PI / 360.0);
    const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    cam.eye_m = {cx, cy, dist};
    cam.target_m = {cx, cy, 0};
    cam.up = {0, 1, 0};
    return cam;
  }

  void writeFig8() {
    if (states.empty()) return;
    Fig8Times times;
    if (s.outputs.fig8_times_s.size() == 3) {
      times.t_s = {s.outputs.fig8_times_s[0], s.outputs.fig8_times_s[1], s.outputs.fig8_times_s[2]};
      times.source = "scenario";
    } else {
      times = fig8Times(store, s.simulation.duration_s);
    }
    static constexpr std::array<const char*, 4> kLabels{"(a) initial position", "(b) free-space motion", "(c) contact",
                                                        "(d) captured"};
    std::vector<double> panel_t(times.t_s.begin(), times.t_s.end());
    // A capture run adds (d): halfway from the grasp (the first telemetry row of phase 3, captured) to the run's end.
    if (s.system.gripper.enabled) {
      const auto* ph = store.column("phase");
      const auto* t = store.column("t_s");
      if (ph != nullptr && t != nullptr)
        for (std::size_t i = 0; i < ph->size() && i < t->size(); ++i)
          if ((*ph)[i] > 2.5f && (*ph)[i] < 3.5f) {
            panel_t.push_back(0.5 * ((*t)[i] + s.simulation.duration_s));
            break;
          }
    }
    std::vector<render::Image> parts;
    for (std::size_t i = 0; i < panel_t.size(); ++i) {
      const long k = std::clamp<long>(std::lround(panel_t[i] * s.render.fps), 0, static_cast<long>(states.size()) - 1);
      const plant::PlantState& st = states[static_cast<std::size_t>(k)];
      // A run that never touched says so in (c) instead of calling its last frame "contact" (issue 11).
      const char* label = i == 2 && times.source == "fallback" ? "(c) no contact" : kLabels[i];
      render::SceneSnapshot scene = buildScene(s, st, {label, fmtTime(st.t_s)});
      if (s.render.camera.keyframes.empty() && s.render.camera.preset != "custom") scene.camera = fig8Camera();
      render::ScenePolyline whole;
      for (const auto& p : ee_path) whole.points_m.push_back(p);
      whole.color_rgba = {kPathRgba[0], kPathRgba[1], kPathRgba[2], 0.30f};
      whole.width_px = 2.0f;
      render::ScenePolyline done;
      done.points_m.assign(ee_path.begin(), ee_path.begin() + k + 1);
      done.color_rgba = kPathRgba;
      done.width_px = 3.0f;
      scene.polylines.push_back(std::move(whole));
      scene.polylines.push_back(std::move(done));
      parts.push_back(renderer->render(scene));
    }
    render::writePng((dir / "fig8.png").string(), hconcat(parts, std::max(4, s.render.width / 160)));
  }

  // Frame k's scene: the state, the caption (`title` instead of the version and name when given), the EE path so far,
  // the live panels.
  render::SceneSnapshot scene(const plant::PlantState& st, const FrameInfo& info, const std::string& title = "");

  void writePlots() {
    const int w = s.outputs.plot_size_px[0], h = s.outputs.plot_size_px[1];
    const render::RendererConfig rc = plotConfig(s, data_dir);
    const FigureOptions fo{s.outputs.plot_window_s, s.outputs.plot_paper_titles};
    const auto figures = paperFigures(store, w, h, rc.font_size_px, fo);
    if (s.outputs.plot_format != "svg") {
      std::optional<render::Renderer> plots;
      start(plots, rc, data_dir);
      for (const Figure& f : figures) render::writePng((dir / "plots" / f.file).string(), plots->renderPlots(f.panels, kPaperRgb, {f.title}));
    }
    if (s.outputs.plot_format != "png")
      for (const Figure& f : figures)
        writeSvg(dir / "plots" / fs::path(f.file).replace_extension(".svg"), plotsSvg(f.panels, w, h, rc.font_size_px, f.title));
  }
};

class DrawerBackend final : public FrameBackend {
 public:
  DrawerBackend(const scenario::Scenario& s, std::vector<std::string> columns, const fs::path& data_dir)
      : impl_(std::make_unique<Drawer>(s, std::move(columns), data_dir)) {}
  void open(const fs::path& dir) override;
  void record(const std::vector<double>& row) override;
  void frame(long k, const plant::PlantState& state, const FrameInfo& info) override;
  void pass(const plant::PlantState& state) override;
  void finish() override;

 private:
  std::unique_ptr<Drawer> impl_;
};

void DrawerBackend::open(const fs::path& dir) {
  impl_->dir = dir;
  const auto& s = impl_->s;
  if (s.outputs.snapshot_every_frames > 0 || !s.outputs.snapshot_times_s.empty())
    fs::create_directories(dir / "snapshots");
  if (s.outputs.plots) fs::create_directories(dir / "plots");
  if (s.outputs.video) {
    render::VideoConfig vc;
    vc.width = s.render.width;
    vc.height = s.render.height;
    vc.fps = s.render.fps;
    vc.crf = s.outputs.video_crf;
    vc.preset = s.outputs.video_preset;
    vc.threads = s.outputs.video_threads;
    impl_->video = std::make_unique<render::VideoWriter>((dir / "video.mp4").string(), vc);
  }
  impl_->startDrawer();
}

void DrawerBackend::record(const std::vector<double>& row) {
  impl_->store.add(row);
}

render::SceneSnapshot Drawer::scene(const plant::PlantState& st, const FrameInfo& info, const std::string& title) {
  controller = info.controller;
  ee_path.push_back({st.ee.position_m[0], st.ee.position_m[1], kPathZ_m});
  if (s.outputs.fig8) states.push_back(st);
  std::vector<std::string> caption;
  if (s.render.caption)
    caption = {!title.empty() ? title : s.render.theme == "publication" ? s.name : std::string("ccsim ") + kVersion + "  |  " + s.name,
               fmtTime(st.t_s, info.time_decimals), "controller: " + info.controller, "phase: " + phaseText(info)};
  render::SceneSnapshot scene = buildScene(s, st, std::move(caption));
  if (s.render.ee_path && ee_path.size() >= 2) {
    render::ScenePolyline path;
    path.points_m = ee_path;
    // On the publication theme's light table the presentation's yellow is too faint: a dark amber.
    path.color_rgba = s.render.theme == "publication" ? std::array<float, 4>{0.80f, 0.45f, 0.00f, 0.95f} : kPathRgba;
    path.width_px = 2.5f;
    scene.polylines.push_back(std::move(path));
  }
  scene.panels = livePanels(st.t_s);
  return scene;
}

void DrawerBackend::frame(long k, const plant::PlantState& st, const FrameInfo& info) {
  auto& m = *impl_;
  const auto& s = m.s;
  render::SceneSnapshot scene = m.scene(st, info);
  const bool every = s.outputs.snapshot_every_frames > 0 && k % s.outputs.snapshot_every_frames == 0;
  const bool snapshot = every || m.snapshot_frames.count(k) > 0;
  m.enqueue(FrameJob{k, std::move(scene), snapshot, snapshot ? snapshotName(s, k, st.t_s, info.time_decimals) : ""});
}

void DrawerBackend::pass(const plant::PlantState& st) {
  impl_->ee_path.push_back({st.ee.position_m[0], st.ee.position_m[1], kPathZ_m});
}

void DrawerBackend::finish() {
  auto& m = *impl_;
  if (m.drawer) m.drawer->finish();  // draws what is queued; rethrows a drawing failure
  if (m.video) m.video->finish();
  if (m.s.outputs.fig8) m.writeFig8();
  if (m.s.outputs.plots) m.writePlots();
}

// ---- several runs in one film (`ccsim montage`) -------------------------------------------------------------------

// One figure with every run's series of `kinds` on shared axes: run i's series take palette colour i, its name
// leads the legend entry; the desired force is drawn once, from the first run.
std::vector<Figure> montageFigures(const std::vector<const TelemetryStore*>& stores,
                                   const std::vector<std::string>& labels, int w, int h, float font_px) {
  std::vector<Figure> figs = paperFigures(*stores.front(), w, h, font_px);
  figs.pop_back();  // torques: runs' joints and wheels differ; one figure a run is clearer (their own plots/)
  const std::vector<std::vector<std::string>> kinds{{"force"}, {"ee_error_x", "ee_error_y", "ee_angle_error", "attitude_error"}};
  for (std::size_t f = 0; f < figs.size(); ++f) {
    figs[f].title += ", " + std::to_string(stores.size()) + " runs";
    for (std::size_t p = 0; p < figs[f].panels.size(); ++p) {
      render::PlotPanel& panel = figs[f].panels[p];
      PanelOptions o;
      o.theme = render::PlotTheme::Light;
      o.max_points = 2 * static_cast<std::size_t>(std::ceil(panel.width_px));
      std::vector<render::PlotSeries> merged;
      // The desired force once: the first run's that asks for a force at all (an MBPD run's is zero throughout).
      std::size_t with_fd = 0;
      for (std::size_t r = stores.size(); r-- > 0;) {
        const auto* fd = stores[r]->column("contact_force_desired_N");
        if (fd != nullptr && std::any_of(fd->begin(), fd->end(), [](float v) { return v != 0.0f; })) with_fd = r;
      }
      for (std::size_t r = 0; r < stores.size(); ++r) {
        render::PlotPanel one = makePanel(kinds[f][p], *stores[r], o);
        for (auto& series : one.series) {
          const bool desired = series.dashed;
          if (desired && r != with_fd) continue;
          if (kinds[f][p] == "force" && series.label == "measured") continue;  // true force only: one curve a run
          if (!desired) {
            series.color_rgba = montagePalette(r);
            series.label = labels[r] + (series.label.empty() ? "" : " " + series.label);
          }
          merged.push_back(std::move(series));
        }
      }
      panel.series = std::move(merged);
      if (!panel.series.empty()) panel.no_data_text.clear();
    }
  }
  return figs;
}

void drawMontage(const MontageJob& job) {
  const scenario::Scenario& film = job.film;
  const int W = film.render.width, H = film.render.height;
  const int tw = W / job.cols / 2 * 2, th = H / job.rows / 2 * 2;  // overlay: one tile, the whole film
  std::vector<scenario::Scenario> tile_scenarios(job.tiles.size());  // a Drawer holds a reference to its scenario
  std::vector<std::unique_ptr<Drawer>> tiles;
  for (std::size_t i = 0; i < job.tiles.size(); ++i) {
    const MontageTile& t = job.tiles[i];
    scenario::Scenario& ts = tile_scenarios[i] = t.scenario;
    ts.render.width = tw;
    ts.render.height = th;
    // Text scaled with the tile, so that the live panels keep room for their curves.
    const double scale = std::min(static_cast<double>(tw) / t.scenario.render.width,
                                  static_cast<double>(th) / t.scenario.render.height);
    ts.render.font_size_px = std::max(10, static_cast<int>(std::lround(t.scenario.render.font_size_px * std::min(1.0, scale))));
    ts.outputs.fig8 = false;
    ts.outputs.plots = false;
    ts.outputs.video = false;
    ts.outputs.snapshot_every_frames = 0;
    ts.outputs.snapshot_times_s.clear();
    tiles.push_back(std::make_unique<Drawer>(ts, t.columns, job.data_dir));
  }
  std::unique_ptr<render::VideoWriter> video;
  if (film.outputs.video) {
    render::VideoConfig vc;
    vc.width = W;
    vc.height = H;
    vc.fps = film.render.fps;
    vc.crf = film.outputs.video_crf;
    vc.preset = film.outputs.video_preset;
    vc.threads = film.outputs.video_threads;
    video = std::make_unique<render::VideoWriter>((job.dir / "video.mp4").string(), vc);
  }
  if (film.outputs.snapshot_every_frames > 0) fs::create_directories(job.dir / "snapshots");
  render::Image canvas;
  canvas.width = W;
  canvas.height = H;
  const std::size_t n_frames = job.tiles.front().states.size();
  std::vector<std::size_t> fed(job.tiles.size(), 0);
  for (std::size_t j = 0; j < n_frames; ++j) {
    canvas.rgba.assign(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 4, 0);
    for (std::size_t px = 3; px < canvas.rgba.size(); px += 4) canvas.rgba[px] = 255;  // opaque black gutters
    // Every run's scene at frame j (its live panels fed the rows it had logged by then).
    std::vector<render::SceneSnapshot> scenes;
    std::vector<std::string> phases;
    for (std::size_t i = 0; i < job.tiles.size(); ++i) {
      const MontageTile& t = job.tiles[i];
      Drawer& d = *tiles[i];
      for (; fed[i] < t.rows[j] && fed[i] < t.telemetry.size(); ++fed[i]) d.store.add(t.telemetry[fed[i]]);
      const FrameInfo info{t.controller, t.ended[j] ? "ended" : t.phases[j], 2};
      scenes.push_back(d.scene(t.states[j], info, t.label + (t.ended[j] ? "  (ended)" : "")));
      phases.push_back(info.phase);
    }
    if (job.overlay) {
      // The first run as it is (its caption, path and panels); every other run's bodies, panel and path ghosted
      // over it in its own colour tint, and named in the caption.
      render::SceneSnapshot& scene = scenes.front();
      for (std::size_t i = 1; i < scenes.size(); ++i) {
        const auto tint = montagePalette(i);
        for (auto& b : scenes[i].bodies) {
          for (int c = 0; c < 3; ++c) b.color_rgba[c] = 0.5f * (b.color_rgba[c] + tint[c]);
          b.color_rgba[3] = 0.35f;
          scene.bodies.push_back(std::move(b));
        }
        for (auto& st : scenes[i].strips) {
          st.color_rgba[3] = 0.35f;
          scene.strips.push_back(std::move(st));
        }
        for (auto& pl : scenes[i].polylines) {
          pl.color_rgba = {tint[0], tint[1], tint[2], 0.8f};
          scene.polylines.push_back(std::move(pl));
        }
        if (!scene.caption_lines.empty())
          scene.caption_lines.push_back("ghost: " + job.tiles[i].label + (job.tiles[i].ended[j] ? " (ended)" : "") +
                                        ", phase " + phases[i]);
      }
      canvas.rgba = tiles[0]->renderer->render(scene).rgba;
    } else {
      for (std::size_t i = 0; i < scenes.size(); ++i) {
        const render::Image& img = tiles[i]->renderer->render(scenes[i]);
        const int x0 = static_cast<int>(i % static_cast<std::size_t>(job.cols)) * (W / job.cols) + (W / job.cols - tw) / 2;
        const int y0 = static_cast<int>(i / static_cast<std::size_t>(job.cols)) * (H / job.rows) + (H / job.rows - th) / 2;
        for (int y = 0; y < img.height; ++y)
          std::memcpy(&canvas.rgba[(static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x0)) * 4],
                      &img.rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) * 4],
                      static_cast<std::size_t>(img.width) * 4);
      }
    }
    if (video) video->addFrame(canvas);
    if (film.outputs.snapshot_every_frames > 0 && j % static_cast<std::size_t>(film.outputs.snapshot_every_frames) == 0) {
      render::writePng((job.dir / "snapshots" / snapshotName(film, static_cast<long>(j), job.tiles.front().states[j].t_s, 2)).string(),
                       canvas);
    }
  }
  if (video) video->finish();
  if (film.outputs.plots) {
    fs::create_directories(job.dir / "plots");
    for (std::size_t i = 0; i < job.tiles.size(); ++i)  // the rest of each run's rows
      for (; fed[i] < job.tiles[i].telemetry.size(); ++fed[i]) tiles[i]->store.add(job.tiles[i].telemetry[fed[i]]);
    const int w = film.outputs.plot_size_px[0], h = film.outputs.plot_size_px[1];
    const render::RendererConfig rc = Drawer::plotConfig(film, job.data_dir);
    std::optional<render::Renderer> plots;
    Drawer::start(plots, rc, job.data_dir);
    std::vector<const TelemetryStore*> stores;
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < tiles.size(); ++i) {
      stores.push_back(&tiles[i]->store);
      labels.push_back(job.tiles[i].label);
    }
    for (const Figure& f : montageFigures(stores, labels, w, h, rc.font_size_px))
      render::writePng((job.dir / "plots" / f.file).string(), plots->renderPlots(f.panels, kPaperRgb, {f.title}));
  }
}

}  // namespace
}  // namespace ccsim::sim

extern "C" __attribute__((visibility("default"))) void ccsim_draw_montage(const ccsim::sim::MontageJob& job) {
  ccsim::sim::drawMontage(job);
}

// The module's one entry point (FrameSink looks it up by this name): starts the renderer, which throws
// render::RenderError before any output exists.
extern "C" __attribute__((visibility("default"))) ccsim::sim::FrameBackend* ccsim_make_frame_backend(
    const ccsim::scenario::Scenario& s, std::vector<std::string> columns, const std::filesystem::path& data_dir) {
  return new ccsim::sim::DrawerBackend(s, std::move(columns), data_dir);
}
