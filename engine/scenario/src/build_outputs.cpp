// buildScenario's trajectory, render, metrics and outputs sections.
#include <algorithm>
#include <utility>

#include "build_common.hpp"

namespace ccsim::scenario::build {

void buildTrajectory(const Node& root, Scenario& s) {
  const Node& traj = at(root, "trajectory");
  s.trajectory.start_s = number(traj, "start_s");
  s.trajectory.duration_s = number(traj, "duration_s");
  s.trajectory.capture_window_s = number(traj, "capture_window_s");
  if (traj.find("joint_goal_deg") != nullptr) s.trajectory.joint_goal_rad = numbers(traj, "joint_goal_deg", kDegToRad);
  const Target& tg = s.system.target;
  // Task laws: the path ends at the target's contact point, the EE along the contact normal, unless given.
  const double ct = std::cos(tg.angle_rad), st = std::sin(tg.angle_rad);
  const Vec2 contact_W{tg.position_m[0] + ct * tg.contact_point_m[0] - st * tg.contact_point_m[1],
                       tg.position_m[1] + st * tg.contact_point_m[0] + ct * tg.contact_point_m[1]};
  s.trajectory.ee_goal_m = traj.find("ee_goal_m") ? vec2(traj, "ee_goal_m") : contact_W;
  s.trajectory.ee_goal_angle_rad =
      traj.find("ee_goal_angle_deg") ? number(traj, "ee_goal_angle_deg") * kDegToRad
                                     : tg.angle_rad + std::atan2(tg.contact_normal[1], tg.contact_normal[0]);
  s.trajectory.has_ee_goal_xyz = traj.find("ee_goal_xyz_m") != nullptr;
  s.trajectory.ee_goal_xyz_m = s.trajectory.has_ee_goal_xyz ? vec3(traj, "ee_goal_xyz_m") : Vec3{0, 0, 0};
  s.trajectory.has_ee_goal_rpy = traj.find("ee_goal_rpy_deg") != nullptr;
  const Vec3 rpy = s.trajectory.has_ee_goal_rpy ? vec3(traj, "ee_goal_rpy_deg") : Vec3{0, 0, 0};
  s.trajectory.ee_goal_rpy_rad = {rpy[0] * kDegToRad, rpy[1] * kDegToRad, rpy[2] * kDegToRad};
}

void buildRender(const Node& root, Scenario& s, Errors& errors) {
  const Node& render = at(root, "render");
  s.render.enabled = flag(render, "enabled");
  s.render.width = integer(render, "width");
  s.render.height = integer(render, "height");
  s.render.fps = integer(render, "fps");
  s.render.antialiasing = text(render, "antialiasing");
  const Node& meshes = at(render, "meshes");
  for (auto [role, mesh] : {std::pair{"base", &s.render.base_mesh}, std::pair{"target", &s.render.target_mesh}}) {
    if (!meshes.find(role)) continue;
    mesh->path = text(meshes, role);
    mesh->where = at(meshes, role).origin.str() + ": render.meshes." + role;
  }
  s.render.font_path = text(render, "font");
  s.render.font_size_px = number(render, "font_size_px");
  const Node& cam = at(render, "camera");
  s.render.camera = CameraSpec{text(cam, "preset"), vec3(cam, "eye_m"), vec3(cam, "target_m"), number(cam, "fov_y_deg"),
                               number(cam, "follow_height_m"), {}};
  auto sameVec = [](const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
  if (s.render.camera.preset == "custom" && sameVec(s.render.camera.eye_m, s.render.camera.target_m))
    errors.push_back(diagnostic(at(cam, "eye_m").origin, "render.camera.eye_m",
                                "the camera's eye is the point it looks at: no view direction"));
  for (const auto& k : at(cam, "keyframes").items) {
    CameraKeyframe kf{number(k, "t_s"), vec3(k, "eye_m"), vec3(k, "target_m"), number(k, "fov_y_deg")};
    // Key paths keep the list index (0-based, as --set and the validator write them).
    const std::string item = "render.camera.keyframes." + std::to_string(s.render.camera.keyframes.size());
    if (sameVec(kf.eye_m, kf.target_m))
      errors.push_back(diagnostic(at(k, "eye_m").origin, item + ".eye_m",
                                  "the camera's eye is the point it looks at: no view direction"));
    if (!s.render.camera.keyframes.empty() && !(kf.t_s > s.render.camera.keyframes.back().t_s))
      errors.push_back(diagnostic(at(k, "t_s").origin, item + ".t_s",
                                  "keyframe times must increase, got " + at(k, "t_s").scalar + " after " +
                                      std::to_string(s.render.camera.keyframes.back().t_s)));
    s.render.camera.keyframes.push_back(kf);
  }
  s.render.caption = flag(render, "caption");
  s.render.theme = text(render, "theme");
  s.render.look = text(render, "look");
  s.render.ee_path = flag(render, "ee_path");
  for (const auto& p : at(render, "panels").items) {
    const auto r = numbers(p, "rect");
    s.render.panels.push_back(PlotPanelSpec{text(p, "plot"), {r.at(0), r.at(1), r.at(2), r.at(3)}, number(p, "window_s")});
    if (r[0] + r[2] > 1.0 + 1e-9 || r[1] + r[3] > 1.0 + 1e-9 || r[2] <= 0 || r[3] <= 0)
      errors.push_back(diagnostic(at(p, "rect").origin, "render.panels." + std::to_string(s.render.panels.size() - 1) + ".rect",
                                  "the panel must have a positive size and lie inside the frame (left + width <= 1, "
                                  "top + height <= 1)"));
  }
}

void buildMetrics(const Node& root, Scenario& s) {
  const Node& mc = at(at(root, "metrics"), "capture");
  auto& m = s.metrics.capture;
  m.hold_s = number(mc, "hold_s");
  m.settled_speed_mps = number(mc, "settled_speed_mps");
  m.settled_rate_radps = number(mc, "settled_rate_dps") * kDegToRad;
  m.detumbled_rate_radps = number(mc, "detumbled_rate_dps") * kDegToRad;
  m.final_window_s = number(mc, "final_window_s");
}

void buildOutputs(const Node& root, Scenario& s, Errors& errors) {
  const Node& out = at(root, "outputs");
  s.outputs.telemetry_every_ticks = integer(out, "telemetry_every_ticks");
  s.outputs.snapshot_every_frames = integer(out, "snapshot_every_frames");
  s.outputs.video = flag(out, "video");
  s.outputs.video_crf = integer(out, "video_crf");
  s.outputs.video_preset = text(out, "video_preset");
  s.outputs.video_threads = integer(out, "video_threads");
  s.outputs.snapshot_times_s = numbers(out, "snapshot_times_s");
  s.outputs.snapshot_names = text(out, "snapshot_names");
  s.outputs.plot_format = text(out, "plot_format");
  s.outputs.plot_window_s = numbers(out, "plot_window_s");
  if (!s.outputs.plot_window_s.empty() &&
      (s.outputs.plot_window_s.size() != 2 || !(s.outputs.plot_window_s[0] < s.outputs.plot_window_s[1])))
    errors.push_back(diagnostic(at(out, "plot_window_s").origin, "outputs.plot_window_s",
                                "expected [t0, t1] with t0 < t1, or [] for the whole run"));
  s.outputs.plot_paper_titles = text(out, "plot_titles") == "paper";
  s.outputs.log = flag(out, "log");
  s.outputs.log_ticks = flag(out, "log_ticks");
  {  // outputs.fig8
    const Node& f8 = at(out, "fig8");
    auto& fig = s.outputs.fig8;
    fig.enabled = flag(f8, "enabled");
    fig.panel_times_s = numbers(f8, "panel_times_s");
    for (const auto& label : at(f8, "labels").items) fig.labels.push_back(label.scalar);
    fig.width_px = static_cast<int>(number(f8, "width_px"));
    fig.columns = static_cast<int>(number(f8, "columns"));
    fig.font_px = static_cast<int>(number(f8, "font_px"));
    for (double t : fig.panel_times_s)
      if (t > s.simulation.duration_s) {
        errors.push_back(diagnostic(at(f8, "panel_times_s").origin, "outputs.fig8.panel_times_s",
                                    "a panel's time is past the end of the run (simulation.duration_s)"));
        break;
      }
    const bool gripper = s.system.gripper.enabled;
    if (!fig.labels.empty() && !fig.panel_times_s.empty() && fig.labels.size() != fig.panel_times_s.size())
      errors.push_back(diagnostic(at(f8, "labels").origin, "outputs.fig8.labels",
                                  "one label a panel: " + std::to_string(fig.panel_times_s.size()) +
                                      " panel_times_s, " + std::to_string(fig.labels.size()) + " labels"));
    else if (!fig.labels.empty() && fig.panel_times_s.empty() && fig.labels.size() != 3 &&
             !(gripper && fig.labels.size() == 4))
      errors.push_back(diagnostic(at(f8, "labels").origin, "outputs.fig8.labels",
                                  std::string("without panel_times_s the figure has 3 panels") +
                                      (gripper ? " (4 when the gripper grasps)" : "") + ", got " +
                                      std::to_string(fig.labels.size()) + " labels"));
    const std::size_t panels = !fig.panel_times_s.empty() ? fig.panel_times_s.size() : gripper ? 4 : 3;
    const int cols = fig.columns > 0 ? std::min<int>(fig.columns, static_cast<int>(panels)) : static_cast<int>(panels);
    if (fig.width_px > 0 && fig.width_px / cols < 64)
      errors.push_back(diagnostic(at(f8, "width_px").origin, "outputs.fig8.width_px",
                                  "panels of " + std::to_string(fig.width_px / cols) + " px (" +
                                      std::to_string(cols) + " a row): at least 64 px each"));
  }
  s.outputs.plots = flag(out, "plots");
  const auto ps = numbers(out, "plot_size_px");
  s.outputs.plot_size_px = {static_cast<int>(ps.at(0)), static_cast<int>(ps.at(1))};
}

}  // namespace ccsim::scenario::build
