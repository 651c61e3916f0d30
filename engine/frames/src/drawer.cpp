// The Drawer (drawer.hpp): a run's scenes, live panels, renderers and plots/, in the ccsim_frames module.
#include "drawer.hpp"

#include "ccsim/ports/capture_phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ccsim/render/image_io.hpp"
#include "ccsim/figures/plot_pdf.hpp"
#include "ccsim/figures/plot_svg.hpp"
#include "ccsim/scene/scene_builder.hpp"
#include "ccsim/version.hpp"

namespace ccsim::frames {
using scene::kChaserBusMesh;
using scene::kGrappleFixtureMesh;
using scene::kTargetBusMesh;
using figures::FigureOptions;
using scene::GeneratedMesh;
using sim::FrameInfo;
using figures::plotsPdf;
using figures::plotsSvg;
using figures::Figure;
using figures::PanelOptions;
using figures::figureKinds;
using figures::makePanel;
using figures::paperFigures;
using figures::plotColumns;
using scene::buildScene;
namespace fs = std::filesystem;


void writeText(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f == nullptr || std::fclose(f) != 0 || !ok) throw render::OutputError("cannot write " + path.string());
}

// Time names are zero-padded to three integer digits and have at least 3 decimals, so that names sort by time and tell
// frames apart.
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

render::VideoConfig videoConfig(const scenario::Scenario& s) {
  render::VideoConfig vc;
  vc.width = s.render.width;
  vc.height = s.render.height;
  vc.fps = s.render.fps;
  vc.crf = s.outputs.video_crf;
  vc.preset = s.outputs.video_preset;
  vc.threads = s.outputs.video_threads;
  return vc;
}

std::string fmtTime(double t, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %*.*f s", decimals + 4, decimals, t);
  return buf;
}

Drawer::Drawer(const scenario::Scenario& sc, std::vector<std::string> cols, const fs::path& dd)
    : s(sc),
      columns(std::move(cols)),
      data_dir(dd),
      // Reserved up front (untouched pages cost no memory) up to 2^22 rows; a longer run grows the columns.
      store(columns, plotted(sc, columns), static_cast<std::size_t>(std::min(std::ceil(expectedRows(sc)) + 1, 4194304.0))) {
  start(renderer, config(sc, data_dir, true), data_dir);
  for (double t : sc.outputs.snapshot_times_s) snapshot_frames.insert(std::lround(t * sc.render.fps));
  live_stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(expectedRows(sc) / kLivePanelPoints)));
}

void Drawer::startRenderThread() {
  renderer->release();  // bound next on the render thread; released there again at its end, for the figures
  render_thread = std::make_unique<render::OrderedWorker<FrameJob>>(
      kQueuedFrames, [this](FrameJob& job) { draw(job); }, [this] { renderer->release(); });
}

void Drawer::draw(const FrameJob& job) {
  const render::Image& img = renderer->render(job.scene);
  if (job.snapshot) {
    render::writePng((dir / "snapshots" / job.snapshot_name).string(), img);
  }
  if (video) video->addFrame(img);
}

void Drawer::enqueue(FrameJob job) {
  try {
    render_thread->push(std::move(job));
  } catch (const std::logic_error&) {
    throw render::RenderError("frame after the frame sink finished");
  }
}

render::RendererConfig Drawer::config(const scenario::Scenario& sc, const fs::path& data_dir, bool frames) {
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
  for (const auto& v : sc.system.spatial.visuals)  // a spatial chaser's URDF meshes fail at start-up too
    if (frames && v.shape == "mesh")
      rc.preload_meshes.emplace_back("system.spatial.urdf (" + sc.system.spatial.urdf_file + ")", v.mesh_file);
  // The realistic look's generated meshes (assets/meshes/, relative to the mesh folder) fail at start-up too.
  if (frames && sc.render.look == "realistic")
    for (const GeneratedMesh* m : {&kChaserBusMesh, &kTargetBusMesh, &kGrappleFixtureMesh})
      rc.preload_meshes.emplace_back("render.look: realistic (" + rc.mesh_dir + ")", m->file);
  return rc;
}

render::RendererConfig Drawer::plotConfig(const scenario::Scenario& sc, const fs::path& data_dir) {
  render::RendererConfig rc = config(sc, data_dir, false);
  rc.width = sc.outputs.plot_size_px[0];
  rc.height = sc.outputs.plot_size_px[1];
  rc.font_size_px = std::clamp(std::round(static_cast<float>(std::min(rc.width, static_cast<int>(rc.height * 1.6))) / 64.0f),
                               11.0f, 48.0f);
  return rc;
}

void Drawer::start(std::optional<render::Renderer>& r, const render::RendererConfig& rc, const fs::path& data_dir) {
  try {
    r.emplace(rc);
  } catch (const render::RenderError& e) {
    throw render::RenderError(std::string("renderer start-up failed (render.font = ") + rc.font_path +
                              "; shaders in " + rc.shader_dir + ", meshes in " + rc.mesh_dir +
                              ", from CCSIM_DATA_DIR or the source tree " + data_dir.string() + "): " + e.what());
  }
}

double Drawer::expectedRows(const scenario::Scenario& sc) {
  const double row_period_s = sc.outputs.telemetry_every_ticks / sc.controller.manipulator_rate_hz;
  return sc.simulation.duration_s / row_period_s;
}

std::vector<std::string> Drawer::plotted(const scenario::Scenario& sc, const std::vector<std::string>& cols) {
  std::vector<std::string> kinds = sc.outputs.plots ? figureKinds() : std::vector<std::string>{};
  for (const auto& p : sc.render.panels) kinds.push_back(p.plot);
  return plotColumns(cols, kinds);
}

std::vector<plot::Panel> Drawer::livePanels(double t_s) const {
  std::vector<plot::Panel> out;
  const auto W = static_cast<float>(s.render.width), H = static_cast<float>(s.render.height);
  for (const auto& spec : s.render.panels) {
    PanelOptions o;
    o.t_end_s = t_s;
    o.window_s = spec.window_s;
    o.stride = live_stride;
    if (s.render.theme == "publication") o.theme = plot::Theme::Light;
    plot::Panel p = makePanel(spec.plot, store, o);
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

std::string Drawer::phaseText(const FrameInfo& info) const {
  // A spatial run's frames carry their phase (its telemetry has no phase column, and its rows lag its frames).
  if (store.rows() == 0 || spatial_geometry) return info.phase;
  const double phase = store.last("phase", NAN);
  // 0 free space, 1 contact; ccc_robust also 2 grasping, 3 captured, 4 missed, and with the rendezvous the
  // supervisor's phases (docs/outputs.md).
  if (std::isfinite(phase)) {
    const long k = std::clamp<long>(std::lround(phase), 0, ports::kLastCapturePhase);
    return k == 0 ? "free space" : ports::phaseName(static_cast<ports::CapturePhase>(k));
  }
  if (store.last("contact_force_N", 0.0) > 0.0) return "contact";
  return info.phase;
}

render::SceneSnapshot Drawer::scene(const plant::PlantState& st, const FrameInfo& info, const std::string& title) {
  controller = info.controller;
  ee_path.push_back({st.ee.position_m[0], st.ee.position_m[1], kPathZ_m});
  if (s.outputs.fig8.enabled) states.push_back(st);
  render::SceneSnapshot scene = buildScene(s, st, caption(st.t_s, info, title));
  addPath(scene);
  scene.panels = livePanels(st.t_s);
  return scene;
}

// The caption's lines (shared by the planar and the spatial frames).
std::vector<std::string> Drawer::caption(double t_s, const FrameInfo& info, const std::string& title) const {
  if (!s.render.caption) return {};
  return {!title.empty() ? title : s.render.theme == "publication" ? s.name : std::string("ccsim ") + kVersion + "  |  " + s.name,
          fmtTime(t_s, info.time_decimals), "controller: " + info.controller, "phase: " + phaseText(info)};
}

// The EE path so far as a polyline, in the theme's colour (empty below two points).
void Drawer::addPath(render::SceneSnapshot& scene) const {
  if (!s.render.ee_path || ee_path.size() < 2) return;
  render::ScenePolyline path;
  path.points_m = ee_path;
  // On the publication theme's light table the presentation's yellow is too faint: a dark amber.
  path.color_rgba = s.render.theme == "publication" ? std::array<float, 4>{0.80f, 0.45f, 0.00f, 0.95f} : kPathRgba;
  path.width_px = 2.5f;
  scene.polylines.push_back(std::move(path));
}

render::SceneSnapshot Drawer::spatialScene(const plant::SpatialPlantState& st, const FrameInfo& info,
                                           const std::string& title) {
  controller = info.controller;
  if (!spatial_geometry) spatial_geometry = scene::spatialGeometry(s);
  ee_path.push_back(st.ee.position_m);
  if (s.outputs.fig8.enabled) spatial_states.push_back(st);
  render::SceneSnapshot scene = scene::buildSpatialScene(s, *spatial_geometry, st, caption(st.t_s, info, title));
  addPath(scene);
  return scene;
}


void writeFigures(const fs::path& plots_dir, const std::vector<Figure>& figures, const scenario::Scenario& s,
                  const fs::path& data_dir) {
  const int w = s.outputs.plot_size_px[0], h = s.outputs.plot_size_px[1];
  const std::string& format = s.outputs.plot_format;
  const render::RendererConfig rc = Drawer::plotConfig(s, data_dir);
  if (format == "png" || format == "both" || format == "all") {
    std::optional<render::Renderer> plots;
    Drawer::start(plots, rc, data_dir);
    for (const Figure& f : figures) render::writePng((plots_dir / f.file).string(), plots->renderPlots(f.panels, kPaperRgb, {f.title}));
  }
  for (const Figure& f : figures) {
    if (format == "svg" || format == "both" || format == "all")
      writeText(plots_dir / fs::path(f.file).replace_extension(".svg"), plotsSvg(f.panels, w, h, rc.font_size_px, f.title));
    if (format == "pdf" || format == "all")
      writeText(plots_dir / fs::path(f.file).replace_extension(".pdf"), plotsPdf(f.panels, w, h, rc.font_size_px, f.title, rc.font_path));
  }
}

void Drawer::writePlots() {
  const FigureOptions fo{s.outputs.plot_window_s, s.outputs.plot_paper_titles};
  writeFigures(dir / "plots", paperFigures(store, s.outputs.plot_size_px[0], s.outputs.plot_size_px[1],
                                           plotConfig(s, data_dir).font_size_px, fo),
               s, data_dir);
}

}  // namespace ccsim::frames
