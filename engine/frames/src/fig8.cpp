// Fig. 8 (fig8.png): the paper's snapshots of a run, (a) initial position, (b) free-space motion, (c) contact and,
// for a capture run, (d) captured, drawn from the states the Drawer kept, with the EE path; of a planar or a spatial
// run.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "ccsim/render/image_io.hpp"
#include "ccsim/scene/fig8_layout.hpp"
#include "ccsim/scene/scene_builder.hpp"
#include "ccsim/scene/spatial_scene.hpp"
#include "drawer.hpp"

namespace ccsim::frames {
using scene::fig8Layout;
using figures::Fig8Times;
using scene::Fig8Layout;
using scene::buildScene;
using scene::fig8Label;
namespace fs = std::filesystem;

// Top-down, framing the chaser's and target's start and the whole EE path (like the paper's photos).
render::Camera Drawer::fig8Camera() const {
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

std::vector<double> Drawer::fig8PanelTimes(bool& never_touched) const {
  const auto& spec = s.outputs.fig8;
  never_touched = false;
  if (!spec.panel_times_s.empty()) return spec.panel_times_s;
  const Fig8Times times = fig8Times(store, s.simulation.duration_s);
  std::vector<double> panel_t(times.t_s.begin(), times.t_s.end());
  never_touched = times.source == "fallback";
  // A capture run adds (d): halfway from the grasp to the run's end. The grasp: the first telemetry row of phase 3
  // (captured); a spatial run's telemetry has no phase, and there it is the first row whose gripper_state is 2
  // (holding).
  if (s.system.gripper.enabled) {
    const auto* ph = store.column("phase");
    const auto* gs = store.column("gripper_state");
    const auto* t = store.column("t_s");
    const auto* by = ph != nullptr ? ph : gs;
    const float lo = ph != nullptr ? 2.5f : 1.5f, hi = ph != nullptr ? 3.5f : 2.5f;
    if (by != nullptr && t != nullptr)
      for (std::size_t i = 0; i < by->size() && i < t->size(); ++i)
        if ((*by)[i] > lo && (*by)[i] < hi) {
          panel_t.push_back(0.5 * ((*t)[i] + s.simulation.duration_s));
          break;
        }
  }
  return panel_t;
}

void Drawer::placePanel(render::Image& fig, const render::Image& part, int x0, int y0) {
  for (int y = 0; y < part.height && y0 + y < fig.height; ++y)
    std::memcpy(&fig.rgba[(static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(fig.width) + static_cast<std::size_t>(x0)) * 4],
                &part.rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(part.width) * 4],
                static_cast<std::size_t>(std::min(part.width, fig.width - x0)) * 4);
}

// A planar run's panels top-down (fig8Camera), a spatial run's from one oblique camera that holds every panel's state
// (scene::spatialOverviewCamera), so that the panels compare; each with the whole EE path faint and the path so far.
void Drawer::writeFig8() {
  const bool spatial = !spatial_states.empty();
  const std::size_t n_states = spatial ? spatial_states.size() : states.size();
  if (n_states == 0) return;
  bool never_touched = false;
  const std::vector<double> panel_t = fig8PanelTimes(never_touched);
  const Fig8Layout layout = fig8Layout(s, panel_t.size());
  // Panels of another size or font than the frames' get a renderer of their own.
  std::optional<render::Renderer> own;
  if (layout.own_renderer) {
    render::RendererConfig rc = config(s, data_dir, true);
    rc.width = layout.panel_w;
    rc.height = layout.panel_h;
    if (layout.font_px > 0) rc.font_size_px = layout.font_px;
    start(own, rc, data_dir);
  }
  render::Renderer& r = own ? *own : *renderer;
  render::Image fig;
  fig.width = layout.width;
  fig.height = layout.height;
  fig.rgba.assign(static_cast<std::size_t>(fig.width) * static_cast<std::size_t>(fig.height) * 4, 255);  // white
  std::vector<long> frame_of(panel_t.size());
  for (std::size_t i = 0; i < panel_t.size(); ++i)
    frame_of[i] = std::clamp<long>(std::lround(panel_t[i] * s.render.fps), 0, static_cast<long>(n_states) - 1);
  std::optional<render::Camera> spatial_camera;
  if (spatial) {
    std::vector<const plant::SpatialPlantState*> shown;
    for (long k : frame_of) shown.push_back(&spatial_states[static_cast<std::size_t>(k)]);
    spatial_camera = scene::spatialOverviewCamera(s, *spatial_geometry, shown);
  }
  for (std::size_t i = 0; i < panel_t.size(); ++i) {
    const long k = frame_of[i];
    render::SceneSnapshot scene;
    if (spatial) {
      const plant::SpatialPlantState& st = spatial_states[static_cast<std::size_t>(k)];
      scene = scene::buildSpatialScene(s, *spatial_geometry, st, {fig8Label(s, i, never_touched), fmtTime(st.t_s)});
      scene.camera = *spatial_camera;
    } else {
      const plant::PlantState& st = states[static_cast<std::size_t>(k)];
      scene = buildScene(s, st, {fig8Label(s, i, never_touched), fmtTime(st.t_s)});
      if (s.render.camera.keyframes.empty() && s.render.camera.preset != "custom") scene.camera = fig8Camera();
    }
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
    placePanel(fig, r.render(scene), layout.x(i), layout.y(i));
  }
  render::writePng((dir / "fig8.png").string(), fig);
}

}  // namespace ccsim::frames
