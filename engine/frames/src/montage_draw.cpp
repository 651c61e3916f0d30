// `ccsim montage`'s drawing (engine/sim/src/montage.cpp builds the timeline): runs side by side or overlaid on one
// clock, and their figures on shared axes, in the ccsim_frames module.
#include <algorithm>
#include <cmath>

#include "ccsim/render/image_io.hpp"
#include "drawer.hpp"

namespace ccsim::frames {
using figures::PanelOptions;
using sim::FrameInfo;
using sim::MontageJob;
using sim::MontageTile;
using figures::Figure;
namespace fs = std::filesystem;
namespace {

// Run i's colour in a montage's figures (Okabe-Ito).
std::array<float, 4> montagePalette(std::size_t i) {
  static constexpr std::array<std::array<float, 4>, 6> kRuns{{{0.00f, 0.45f, 0.70f, 1}, {0.84f, 0.37f, 0.00f, 1},
                                                              {0.00f, 0.62f, 0.45f, 1}, {0.80f, 0.47f, 0.65f, 1},
                                                              {0.34f, 0.71f, 0.91f, 1}, {0.90f, 0.62f, 0.00f, 1}}};
  return kRuns[i % kRuns.size()];
}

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
      plot::Panel& panel = figs[f].panels[p];
      PanelOptions o;
      o.theme = plot::Theme::Light;
      o.max_points = 2 * static_cast<std::size_t>(std::ceil(panel.width_px));
      std::vector<plot::Series> merged;
      // The desired force once: the first run's that asks for a force at all (an MBPD run's is zero throughout).
      std::size_t with_fd = 0;
      for (std::size_t r = stores.size(); r-- > 0;) {
        const auto* fd = stores[r]->column("contact_force_desired_N");
        if (fd != nullptr && std::any_of(fd->begin(), fd->end(), [](float v) { return v != 0.0f; })) with_fd = r;
      }
      for (std::size_t r = 0; r < stores.size(); ++r) {
        plot::Panel one = makePanel(kinds[f][p], *stores[r], o);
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

}  // namespace

namespace {

// Each run's own Drawer, for a tile of tw x th: its text scaled with the tile (so that the live panels keep room for
// their curves), none of its own files. `tile_scenarios` outlives them (a Drawer holds a reference to its scenario).
std::vector<std::unique_ptr<Drawer>> tileDrawers(const MontageJob& job, int tw, int th,
                                                 std::vector<scenario::Scenario>& tile_scenarios) {
  tile_scenarios.resize(job.tiles.size());
  std::vector<std::unique_ptr<Drawer>> tiles;
  for (std::size_t i = 0; i < job.tiles.size(); ++i) {
    const MontageTile& t = job.tiles[i];
    scenario::Scenario& ts = tile_scenarios[i] = t.scenario;
    ts.render.width = tw;
    ts.render.height = th;
    const double scale = std::min(static_cast<double>(tw) / t.scenario.render.width,
                                  static_cast<double>(th) / t.scenario.render.height);
    ts.render.font_size_px = std::max(10, static_cast<int>(std::lround(t.scenario.render.font_size_px * std::min(1.0, scale))));
    ts.outputs.fig8.enabled = false;
    ts.outputs.plots = false;
    ts.outputs.video = false;
    ts.outputs.snapshot_every_frames = 0;
    ts.outputs.snapshot_times_s.clear();
    tiles.push_back(std::make_unique<Drawer>(ts, t.columns, job.data_dir));
  }
  return tiles;
}

std::unique_ptr<render::VideoWriter> montageVideo(const MontageJob& job) {
  const scenario::Scenario& film = job.film;
  if (!film.outputs.video) return nullptr;
  return std::make_unique<render::VideoWriter>((job.dir / "video.mp4").string(), videoConfig(film));
}

// The overlay: the first run as it is (its caption, path and panels); every other run's bodies, panel and path
// ghosted over it in its own colour tint, and named in the caption.
void ghostOver(const MontageJob& job, std::size_t j, std::vector<render::SceneSnapshot>& scenes,
               const std::vector<std::string>& phases) {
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
}

// The grid: each run's frame centred in its cell of the canvas.
void tileInto(const MontageJob& job, const std::vector<std::unique_ptr<Drawer>>& tiles,
              const std::vector<render::SceneSnapshot>& scenes, int tw, int th, render::Image& canvas) {
  const int W = canvas.width, H = canvas.height;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const render::Image& img = tiles[i]->renderer->render(scenes[i]);
    const int x0 = static_cast<int>(i % static_cast<std::size_t>(job.cols)) * (W / job.cols) + (W / job.cols - tw) / 2;
    const int y0 = static_cast<int>(i / static_cast<std::size_t>(job.cols)) * (H / job.rows) + (H / job.rows - th) / 2;
    Drawer::placePanel(canvas, img, x0, y0);
  }
}

// plots/: every run's curves on one figure each, after the rest of each run's rows.
void montagePlots(const MontageJob& job, const std::vector<std::unique_ptr<Drawer>>& tiles,
                  std::vector<std::size_t>& fed) {
  const scenario::Scenario& film = job.film;
  fs::create_directories(job.dir / "plots");
  for (std::size_t i = 0; i < job.tiles.size(); ++i)
    for (; fed[i] < job.tiles[i].telemetry.size(); ++fed[i]) tiles[i]->store.add(job.tiles[i].telemetry[fed[i]]);
  const int w = film.outputs.plot_size_px[0], h = film.outputs.plot_size_px[1];
  std::vector<const TelemetryStore*> stores;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    stores.push_back(&tiles[i]->store);
    labels.push_back(job.tiles[i].label);
  }
  writeFigures(job.dir / "plots", montageFigures(stores, labels, w, h, Drawer::plotConfig(film, job.data_dir).font_size_px),
               film, job.data_dir);
}

}  // namespace

void drawMontage(const MontageJob& job) {
  const scenario::Scenario& film = job.film;
  const int W = film.render.width, H = film.render.height;
  const int tw = W / job.cols / 2 * 2, th = H / job.rows / 2 * 2;  // overlay: one tile, the whole film
  std::vector<scenario::Scenario> tile_scenarios;
  const std::vector<std::unique_ptr<Drawer>> tiles = tileDrawers(job, tw, th, tile_scenarios);
  const std::unique_ptr<render::VideoWriter> video = montageVideo(job);
  if (film.outputs.snapshot_every_frames > 0) fs::create_directories(job.dir / "snapshots");
  render::Image canvas;
  canvas.width = W;
  canvas.height = H;
  const std::size_t n_frames = job.tiles.front().frames();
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
      const std::string title = t.label + (t.ended[j] ? "  (ended)" : "");
      scenes.push_back(t.spatial ? d.spatialScene(t.spatial_states[j], info, title) : d.scene(t.states[j], info, title));
      phases.push_back(info.phase);
    }
    if (job.overlay) {
      ghostOver(job, j, scenes, phases);
      canvas.rgba = tiles[0]->renderer->render(scenes.front()).rgba;
    } else {
      tileInto(job, tiles, scenes, tw, th, canvas);
    }
    if (video) video->addFrame(canvas);
    if (film.outputs.snapshot_every_frames > 0 && j % static_cast<std::size_t>(film.outputs.snapshot_every_frames) == 0) {
      render::writePng((job.dir / "snapshots" / snapshotName(film, static_cast<long>(j), job.tiles.front().t_s(j), 2)).string(),
                       canvas);
    }
  }
  if (video) video->finish();
  if (film.outputs.plots) montagePlots(job, tiles, fed);
}


}  // namespace ccsim::frames

extern "C" __attribute__((visibility("default"))) void ccsim_draw_montage(const ccsim::sim::MontageJob& job) {
  ccsim::frames::drawMontage(job);
}
