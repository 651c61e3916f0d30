#pragma once
// The plant state as log.h5 stores it: one table of named fields, each a fixed number of doubles a sample (its
// width, from the run's dimensions), with a unit and its packing to and from plant::PlantState. The writer and the
// reader use this one table, and docs/outputs.md lists it field by field.
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ccsim/log/run_log.hpp"

namespace ccsim::log::detail {

struct Dims {
  std::size_t joints = 0, wheels = 0, panel_nodes = 0;
};

struct StateField {
  const char* name;
  const char* unit;    // of every value, or a list for a pose ("m, m, rad")
  std::size_t cols;    // values per sample, from the dimensions: a dataset of shape [samples, cols] (1: [samples])
  std::function<void(const plant::PlantState&, double*)> get;
  std::function<void(plant::PlantState&, const double*)> set;
};

inline void putPose(const plant::Pose2& p, double* o) {
  o[0] = p.position_m[0];
  o[1] = p.position_m[1];
  o[2] = p.angle_rad;
}
inline void takePose(plant::Pose2& p, const double* v) {
  p.position_m = {v[0], v[1]};
  p.angle_rad = v[2];
}
template <std::size_t N>
StateField array(const char* name, const char* unit, std::array<double, N> plant::PlantState::*m) {
  return {name, unit, N, [m](const plant::PlantState& s, double* o) { for (std::size_t i = 0; i < N; ++i) o[i] = (s.*m)[i]; },
          [m](plant::PlantState& s, const double* v) { for (std::size_t i = 0; i < N; ++i) (s.*m)[i] = v[i]; }};
}
inline StateField scalar(const char* name, const char* unit, double plant::PlantState::*m) {
  return {name, unit, 1, [m](const plant::PlantState& s, double* o) { o[0] = s.*m; },
          [m](plant::PlantState& s, const double* v) { s.*m = v[0]; }};
}
inline StateField vector(const char* name, const char* unit, std::size_t n, std::vector<double> plant::PlantState::*m) {
  return {name, unit, n,
          [m, n](const plant::PlantState& s, double* o) { for (std::size_t i = 0; i < n; ++i) o[i] = (s.*m)[i]; },
          [m, n](plant::PlantState& s, const double* v) { (s.*m).assign(v, v + n); }};
}
inline StateField pose(const char* name, plant::Pose2 plant::PlantState::*m) {
  return {name, "m, m, rad", 3, [m](const plant::PlantState& s, double* o) { putPose(s.*m, o); },
          [m](plant::PlantState& s, const double* v) { takePose(s.*m, v); }};
}

// Every field, in the order the datasets are written.
inline std::vector<StateField> stateFields(const Dims& d) {
  using S = plant::PlantState;
  std::vector<StateField> f;
  f.push_back(scalar("t_s", "s", &S::t_s));
  f.push_back(pose("base_pose", &S::base));
  f.push_back(array("base_velocity_mps", "m/s", &S::base_velocity_mps));
  f.push_back(scalar("base_rate_radps", "rad/s", &S::base_rate_radps));
  f.push_back(vector("wheel_angle_rad", "rad", d.wheels, &S::wheel_angle_rad));
  f.push_back(vector("wheel_rate_radps", "rad/s", d.wheels, &S::wheel_rate_radps));
  f.push_back(vector("joint_angle_rad", "rad", d.joints, &S::joint_angle_rad));
  f.push_back(vector("joint_rate_radps", "rad/s", d.joints, &S::joint_rate_radps));
  const std::size_t n = d.joints;
  f.push_back({"link_com_pose", "m, m, rad", 3 * n,
               [n](const S& s, double* o) { for (std::size_t i = 0; i < n; ++i) putPose(s.link_com[i], o + 3 * i); },
               [n](S& s, const double* v) {
                 s.link_com.resize(n);
                 for (std::size_t i = 0; i < n; ++i) takePose(s.link_com[i], v + 3 * i);
               }});
  f.push_back(pose("ee_pose", &S::ee));
  f.push_back(pose("target_pose", &S::target));
  f.push_back(array("target_velocity_mps", "m/s", &S::target_velocity_mps));
  f.push_back(scalar("target_rate_radps", "rad/s", &S::target_rate_radps));
  f.push_back(scalar("contact_force_N", "N", &S::contact_force_N));
  f.push_back(array("contact_force_W_N", "N", &S::contact_force_W_N));
  f.push_back(array("contact_point_W_m", "m", &S::contact_point_W_m));
  const std::size_t p = d.panel_nodes;
  f.push_back({"panel_nodes_m", "m", 2 * p,
               [p](const S& s, double* o) {
                 for (std::size_t i = 0; i < p; ++i) {
                   o[2 * i] = s.panel_nodes_m[i][0];
                   o[2 * i + 1] = s.panel_nodes_m[i][1];
                 }
               },
               [p](S& s, const double* v) {
                 s.panel_nodes_m.resize(p);
                 for (std::size_t i = 0; i < p; ++i) s.panel_nodes_m[i] = {v[2 * i], v[2 * i + 1]};
               }});
  f.push_back(scalar("panel_tip_deflection_m", "m", &S::panel_tip_deflection_m));
  f.push_back(array("slosh_displacement_m", "m", &S::slosh_displacement_m));
  f.push_back(array("slosh_velocity_mps", "m/s", &S::slosh_velocity_mps));
  f.push_back({"gripper_state", "0 open, 1 closing, 2 holding, 3 closed on nothing", 1,
               [](const S& s, double* o) { o[0] = s.gripper_state; },
               [](S& s, const double* v) { s.gripper_state = static_cast<int>(std::lround(v[0])); }});
  f.push_back(scalar("gripper_closure", "0 open .. 1 closed", &S::gripper_closure));
  f.push_back(scalar("grasp_time_s", "s (-1: not yet)", &S::grasp_time_s));
  f.push_back(array("grasp_force_W_N", "N", &S::grasp_force_W_N));
  f.push_back(scalar("grasp_torque_Nm", "N m", &S::grasp_torque_Nm));
  f.push_back(array("momentum_Ns", "N s", &S::momentum_Ns));
  f.push_back(scalar("angular_momentum_z_Nms", "N m s", &S::angular_momentum_z_Nms));
  f.push_back(scalar("momentum_scale_Ns", "N s", &S::momentum_scale_Ns));
  f.push_back(scalar("angular_momentum_scale_Nms", "N m s", &S::angular_momentum_scale_Nms));
  return f;
}

}  // namespace ccsim::log::detail
