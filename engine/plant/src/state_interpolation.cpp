// A state between two plant states, for the frames taken between plant steps (the run's and the re-render's).
#include <algorithm>
#include <cmath>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/spatial.hpp"

namespace ccsim::plant {
namespace {

double lerp(double a, double b, double t) { return a + (b - a) * t; }
double lerpAngle(double a, double b, double t) { return a + std::remainder(b - a, 2 * M_PI) * t; }
Pose2 lerpPose(const Pose2& a, const Pose2& b, double t) {
  return {{lerp(a.position_m[0], b.position_m[0], t), lerp(a.position_m[1], b.position_m[1], t)},
          lerpAngle(a.angle_rad, b.angle_rad, t)};
}

// Positions linearly, the orientation along the great circle between the two (slerp, the shorter way round: q and −q
// are one rotation), its result unit to rounding.
SpatialPose slerpPose(const SpatialPose& a, const SpatialPose& b, double t) {
  SpatialPose p;
  for (std::size_t i = 0; i < 3; ++i) p.position_m[i] = lerp(a.position_m[i], b.position_m[i], t);
  double dot = 0;
  for (std::size_t i = 0; i < 4; ++i) dot += a.orientation[i] * b.orientation[i];
  const double sign = dot < 0 ? -1.0 : 1.0;
  dot = std::min(1.0, std::fabs(dot));
  const double theta = std::acos(dot);
  // Below 1e-6 rad apart, sin θ loses its digits: the linear blend (renormalised) is the same rotation to 1e-12.
  double wa = 1 - t, wb = t;
  if (theta > 1e-6) {
    wa = std::sin((1 - t) * theta) / std::sin(theta);
    wb = std::sin(t * theta) / std::sin(theta);
  }
  double n = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    p.orientation[i] = wa * a.orientation[i] + sign * wb * b.orientation[i];
    n += p.orientation[i] * p.orientation[i];
  }
  n = std::sqrt(n);
  for (double& c : p.orientation) c /= n;
  return p;
}

}  // namespace

SpatialPlantState interpolate(const SpatialPlantState& a, const SpatialPlantState& b, double t) {
  SpatialPlantState s = b;
  s.t_s = lerp(a.t_s, b.t_s, t);
  s.base = slerpPose(a.base, b.base, t);
  for (std::size_t i = 0; i < s.link.size() && i < a.link.size(); ++i) s.link[i] = slerpPose(a.link[i], b.link[i], t);
  for (std::size_t i = 0; i < s.joint_angle_rad.size() && i < a.joint_angle_rad.size(); ++i)
    s.joint_angle_rad[i] = lerp(a.joint_angle_rad[i], b.joint_angle_rad[i], t);
  for (std::size_t i = 0; i < s.wheel_angle_rad.size() && i < a.wheel_angle_rad.size(); ++i)
    s.wheel_angle_rad[i] = lerp(a.wheel_angle_rad[i], b.wheel_angle_rad[i], t);
  s.ee = slerpPose(a.ee, b.ee, t);
  if (a.has_target && b.has_target) s.target = slerpPose(a.target, b.target, t);
  s.contact_force_N = lerp(a.contact_force_N, b.contact_force_N, t);
  for (std::size_t i = 0; i < 3; ++i) {
    s.contact_force_W_N[i] = lerp(a.contact_force_W_N[i], b.contact_force_W_N[i], t);
    s.contact_moment_W_Nm[i] = lerp(a.contact_moment_W_Nm[i], b.contact_moment_W_Nm[i], t);
    s.slosh_displacement_m[i] = lerp(a.slosh_displacement_m[i], b.slosh_displacement_m[i], t);
  }
  s.gripper_closure = lerp(a.gripper_closure, b.gripper_closure, t);
  return s;
}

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
