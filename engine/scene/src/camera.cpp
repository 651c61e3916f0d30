#include "ccsim/scene/camera.hpp"

#include <algorithm>
#include <cmath>

#include "ccsim/scene/scene_builder.hpp"

namespace ccsim::scene {

render::Camera cameraFromKeyframes(const std::vector<scenario::CameraKeyframe>& keys, double t_s) {
  render::Camera cam;
  auto set = [&](const scenario::CameraKeyframe& k) {
    cam.eye_m = k.eye_m;
    cam.target_m = k.target_m;
    cam.fov_y_deg = k.fov_y_deg;
  };
  if (keys.empty()) return cam;
  if (t_s <= keys.front().t_s) {
    set(keys.front());
  } else if (t_s >= keys.back().t_s) {
    set(keys.back());
  } else {
    const auto it = std::upper_bound(keys.begin(), keys.end(), t_s,
                                     [](double t, const scenario::CameraKeyframe& k) { return t < k.t_s; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
    const double w = u * u * (3.0 - 2.0 * u);  // smoothstep: eases in and out of each keyframe
    for (int i = 0; i < 3; ++i) {
      cam.eye_m[i] = a.eye_m[i] + (b.eye_m[i] - a.eye_m[i]) * w;
      cam.target_m[i] = a.target_m[i] + (b.target_m[i] - a.target_m[i]) * w;
    }
    cam.fov_y_deg = a.fov_y_deg + (b.fov_y_deg - a.fov_y_deg) * w;
  }
  // Up: world +y unless the view is (nearly) along it, then +z.
  const double dx = cam.target_m[0] - cam.eye_m[0], dy = cam.target_m[1] - cam.eye_m[1],
               dz = cam.target_m[2] - cam.eye_m[2];
  const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
  cam.up = (len > 0 && std::fabs(dy) / len > 0.9) ? std::array<double, 3>{0, 0, 1} : std::array<double, 3>{0, 1, 0};
  if (len > 0 && std::fabs(dz) / len < 0.7) cam.up = {0, 0, 1};  // a low, oblique view: z up looks natural
  return cam;
}

render::Camera cameraAt(const scenario::Scenario& s, const plant::PlantState& st) {
  const auto& spec = s.render.camera;
  if (!spec.keyframes.empty()) return cameraFromKeyframes(spec.keyframes, st.t_s);
  if (spec.preset == "follow_ee") {
    render::Camera cam;
    cam.fov_y_deg = spec.fov_y_deg;
    cam.eye_m = {st.ee.position_m[0], st.ee.position_m[1], spec.follow_height_m};
    cam.target_m = {st.ee.position_m[0], st.ee.position_m[1], 0.0};
    cam.up = {0, 1, 0};
    return cam;
  }
  return cameraFor(s);
}

}  // namespace ccsim::scene
