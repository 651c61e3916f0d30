// A state between two plant states, for the frames taken between plant steps (the run's and the re-render's).
#include <cmath>

#include "ccsim/plant/plant.hpp"

namespace ccsim::plant {
namespace {

double lerp(double a, double b, double t) { return a + (b - a) * t; }
double lerpAngle(double a, double b, double t) { return a + std::remainder(b - a, 2 * M_PI) * t; }
Pose2 lerpPose(const Pose2& a, const Pose2& b, double t) {
  return {{lerp(a.position_m[0], b.position_m[0], t), lerp(a.position_m[1], b.position_m[1], t)},
          lerpAngle(a.angle_rad, b.angle_rad, t)};
}

}  // namespace

PlantState interpolate(const PlantState& a, const PlantState& b, double t) {
  PlantState s = b;
  s.t_s = lerp(a.t_s, b.t_s, t);
  s.base = lerpPose(a.base, b.base, t);
  for (std::size_t i = 0; i < s.link_com.size() && i < a.link_com.size(); ++i)
    s.link_com[i] = lerpPose(a.link_com[i], b.link_com[i], t);
  for (std::size_t i = 0; i < s.joint_angle_rad.size() && i < a.joint_angle_rad.size(); ++i)
    s.joint_angle_rad[i] = lerp(a.joint_angle_rad[i], b.joint_angle_rad[i], t);
  for (std::size_t i = 0; i < s.wheel_angle_rad.size() && i < a.wheel_angle_rad.size(); ++i)
    s.wheel_angle_rad[i] = lerp(a.wheel_angle_rad[i], b.wheel_angle_rad[i], t);
  s.ee = lerpPose(a.ee, b.ee, t);
  s.target = lerpPose(a.target, b.target, t);
  s.contact_force_N = lerp(a.contact_force_N, b.contact_force_N, t);
  s.gripper_closure = lerp(a.gripper_closure, b.gripper_closure, t);
  for (std::size_t i = 0; i < s.panel_nodes_m.size() && i < a.panel_nodes_m.size(); ++i)
    for (int c = 0; c < 2; ++c) s.panel_nodes_m[i][c] = lerp(a.panel_nodes_m[i][c], b.panel_nodes_m[i][c], t);
  return s;
}

}  // namespace ccsim::plant
