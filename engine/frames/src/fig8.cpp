// Fig. 8 (fig8.png): the paper's snapshots of a run, (a) initial position, (b) free-space motion, (c) contact and,
// for a capture run, (d) captured, drawn from the states the Drawer kept, with the EE path.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "ccsim/render/image_io.hpp"
#include "ccsim/scene/fig8_layout.hpp"
#include "ccsim/scene/scene_builder.hpp"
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

void Drawer::writeFig8() {
  if (states.empty()) return;
  const auto& spec = s.outputs.fig8;
  std::vector<double> panel_t = spec.panel_times_s;
  bool never_touched = false;
  if (panel_t.empty()) {
    const Fig8Times times = fig8Times(store, s.simulation.duration_s);
    panel_t.assign(times.t_s.begin(), times.t_s.end());
    never_touched = times.source == "fallback";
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
  }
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
  for (std::size_t i = 0; i < panel_t.size(); ++i) {
    const long k = std::clamp<long>(std::lround(panel_t[i] * s.render.fps), 0, static_cast<long>(states.size()) - 1);
    const plant::PlantState& st = states[static_cast<std::size_t>(k)];
    render::SceneSnapshot scene = buildScene(s, st, {fig8Label(s, i, never_touched), fmtTime(st.t_s)});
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
    const render::Image& part = r.render(scene);
    const int x0 = layout.x(i), y0 = layout.y(i);
    for (int y = 0; y < part.height && y0 + y < fig.height; ++y)
      std::memcpy(&fig.rgba[(static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(fig.width) + static_cast<std::size_t>(x0)) * 4],
                  &part.rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(part.width) * 4],
                  static_cast<std::size_t>(std::min(part.width, fig.width - x0)) * 4);
  }
  render::writePng((dir / "fig8.png").string(), fig);
}

}  // namespace ccsim::frames
