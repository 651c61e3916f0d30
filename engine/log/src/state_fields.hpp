#pragma once
// The plant state as log.h5 stores it: one table of named fields, each a fixed number of doubles a sample (its
// width, from the run's dimensions), with a unit and its packing to and from the state. A planar run's table packs
// plant::PlantState (stateFields), a spatial run's plant::SpatialPlantState (spatialStateFields). The writer and the
// reader use these tables, and docs/outputs.md lists them field by field.
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "ccsim/log/run_log.hpp"
#include "ccsim/plant/spatial.hpp"

namespace ccsim::log::detail {

struct Dims {
  std::size_t joints = 0, wheels = 0, panel_nodes = 0;
  bool target = false, slosh = false;  // a spatial state's optional parts (a planar state always has its target)
};
inline Dims dims(const LogMeta& m) { return Dims{m.joints, m.wheels, m.panel_nodes, m.has_target, m.has_slosh}; }

template <typename State>
struct StateFieldOf {
  const char* name;
  const char* unit;    // of every value, or a list for a pose ("m, m, rad")
  std::size_t cols;    // values per sample, from the dimensions: a dataset of shape [samples, cols] (1: [samples])
  std::function<void(const State&, double*)> get;
  std::function<void(State&, const double*)> set;
};
using StateField = StateFieldOf<plant::PlantState>;
using SpatialStateField = StateFieldOf<plant::SpatialPlantState>;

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

// ---- a spatial run's state -----------------------------------------------------------------------------------
using SS = plant::SpatialPlantState;
using SpatialFields = std::vector<SpatialStateField>;

// A pose as 7 values: its position, then its quaternion (w, x, y, z; world from body).
inline void putPose(const plant::SpatialPose& p, double* o) {
  for (std::size_t i = 0; i < 3; ++i) o[i] = p.position_m[i];
  for (std::size_t i = 0; i < 4; ++i) o[3 + i] = p.orientation[i];
}
inline void takePose(plant::SpatialPose& p, const double* v) {
  for (std::size_t i = 0; i < 3; ++i) p.position_m[i] = v[i];
  for (std::size_t i = 0; i < 4; ++i) p.orientation[i] = v[3 + i];
}
inline constexpr const char* kPoseUnit = "m, m, m, then the unit quaternion w, x, y, z (world from body)";

template <typename T, typename M>
StateFieldOf<T> member(const char* name, const char* unit, std::size_t n, M T::*m) {
  using V = std::remove_cvref_t<decltype(std::declval<T&>().*m)>;
  if constexpr (std::is_same_v<V, double>) {
    return {name, unit, 1, [m](const T& s, double* o) { o[0] = s.*m; }, [m](T& s, const double* v) { s.*m = v[0]; }};
  } else if constexpr (std::is_same_v<V, int>) {
    return {name, unit, 1, [m](const T& s, double* o) { o[0] = s.*m; },
            [m](T& s, const double* v) { s.*m = static_cast<int>(std::lround(v[0])); }};
  } else if constexpr (std::is_same_v<V, plant::SpatialPose>) {
    return {name, unit, 7, [m](const T& s, double* o) { putPose(s.*m, o); },
            [m](T& s, const double* v) { takePose(s.*m, v); }};
  } else if constexpr (std::is_same_v<V, std::vector<plant::SpatialPose>>) {
    return {name, unit, 7 * n,
            [m, n](const T& s, double* o) { for (std::size_t i = 0; i < n; ++i) putPose((s.*m)[i], o + 7 * i); },
            [m, n](T& s, const double* v) {
              (s.*m).resize(n);
              for (std::size_t i = 0; i < n; ++i) takePose((s.*m)[i], v + 7 * i);
            }};
  } else if constexpr (std::is_same_v<V, std::vector<plant::Vec3>>) {  // x, y, z of each in turn
    return {name, unit, 3 * n,
            [m, n](const T& s, double* o) {
              for (std::size_t i = 0; i < n; ++i)
                for (std::size_t a = 0; a < 3; ++a) o[3 * i + a] = (s.*m)[i][a];
            },
            [m, n](T& s, const double* v) {
              (s.*m).resize(n);
              for (std::size_t i = 0; i < n; ++i)
                for (std::size_t a = 0; a < 3; ++a) (s.*m)[i][a] = v[3 * i + a];
            }};
  } else if constexpr (std::is_same_v<V, std::vector<double>>) {
    return {name, unit, n, [m, n](const T& s, double* o) { for (std::size_t i = 0; i < n; ++i) o[i] = (s.*m)[i]; },
            [m, n](T& s, const double* v) { (s.*m).assign(v, v + n); }};
  } else if constexpr (std::is_same_v<V, std::vector<bool>>) {  // 0 or 1
    return {name, unit, n, [m, n](const T& s, double* o) { for (std::size_t i = 0; i < n; ++i) o[i] = (s.*m)[i] ? 1 : 0; },
            [m, n](T& s, const double* v) {
              (s.*m).assign(n, false);
              for (std::size_t i = 0; i < n; ++i) (s.*m)[i] = v[i] > 0.5;
            }};
  } else {  // std::array<double, N>
    constexpr std::size_t N = std::tuple_size_v<V>;
    return {name, unit, N, [m](const T& s, double* o) { for (std::size_t i = 0; i < N; ++i) o[i] = (s.*m)[i]; },
            [m](T& s, const double* v) { for (std::size_t i = 0; i < N; ++i) (s.*m)[i] = v[i]; }};
  }
}

// Every field of a spatial state, in the order the datasets are written: the target's (and the gripper's, which
// holds it) only with a target, the panel's only with a panel, the slosh mass's only with slosh.
inline SpatialFields spatialStateFields(const Dims& d) {
  const std::size_t n = d.joints, w = d.wheels;
  SpatialFields f;
  f.push_back(member("t_s", "s", 1, &SS::t_s));
  f.push_back(member("base_pose", kPoseUnit, 1, &SS::base));
  f.push_back(member("base_velocity_mps", "m/s (of the base CoM, world)", 1, &SS::base_velocity_mps));
  f.push_back(member("base_angular_velocity_radps", "rad/s (world)", 1, &SS::base_angular_velocity_W_radps));
  f.push_back(member("wheel_angle_rad", "rad (relative to the base)", w, &SS::wheel_angle_rad));
  f.push_back(member("wheel_rate_radps", "rad/s (relative to the base)", w, &SS::wheel_rate_radps));
  f.push_back(member("joint_angle_rad", "rad", n, &SS::joint_angle_rad));
  f.push_back(member("joint_rate_radps", "rad/s", n, &SS::joint_rate_radps));
  f.push_back(member("link_pose", "per link (its frame at its joint), as base_pose", n, &SS::link));
  f.push_back(member("ee_pose", kPoseUnit, 1, &SS::ee));
  if (d.target) {
    f.push_back(member("target_pose", kPoseUnit, 1, &SS::target));
    f.push_back(member("target_velocity_mps", "m/s (of its CoM, world)", 1, &SS::target_velocity_mps));
    f.push_back(member("target_angular_velocity_radps", "rad/s (world)", 1, &SS::target_angular_velocity_W_radps));
    f.push_back(member("contact_force_N", "N (normal, EE on target, > 0 pressing)", 1, &SS::contact_force_N));
    f.push_back(member("contact_force_W_N", "N (EE on target, world)", 1, &SS::contact_force_W_N));
    f.push_back(member("contact_point_W_m", "m (world; 0 without contact)", 1, &SS::contact_point_W_m));
    f.push_back(member("contact_moment_W_Nm", "N m (about the EE point, EE on target, world)", 1, &SS::contact_moment_W_Nm));
    f.push_back(member("gripper_state", "0 open, 1 closing, 2 holding, 3 closed on nothing", 1, &SS::gripper_state));
    f.push_back(member("gripper_closure", "0 open .. 1 closed", 1, &SS::gripper_closure));
    f.push_back(member("grasp_time_s", "s (-1: not yet)", 1, &SS::grasp_time_s));
    f.push_back(member("grasp_force_W_N", "N (the grasp's on the target, world)", 1, &SS::grasp_force_W_N));
    f.push_back(member("grasp_torque_Nm", "N m (the grasp's on the target about its CoM, world)", 1, &SS::grasp_torque_Nm));
  }
  if (d.panel_nodes > 0) {
    f.push_back(member("panel_nodes_m", "m (world; x, y, z of each truss node)", d.panel_nodes, &SS::panel_nodes_m));
    f.push_back(member("panel_tip_deflection_m", "m (flatwise, along the panel's normal)", 1, &SS::panel_tip_deflection_m));
    f.push_back(member("panel_tip_edgewise_m", "m (across its width)", 1, &SS::panel_tip_edgewise_m));
    f.push_back(member("panel_tip_twist_rad", "rad (about its axis)", 1, &SS::panel_tip_twist_rad));
    f.push_back(member("panel_potential_J", "J (its springs')", 1, &SS::panel_potential_J));
  }
  if (d.slosh) {
    f.push_back(member("slosh_displacement_m", "m (from the base CoM, base axes)", 1, &SS::slosh_displacement_m));
    f.push_back(member("slosh_velocity_mps", "m/s (base axes)", 1, &SS::slosh_velocity_mps));
    f.push_back(member("slosh_potential_J", "J", 1, &SS::slosh_potential_J));
  }
  f.push_back(member("kinetic_energy_J", "J", 1, &SS::kinetic_energy_J));
  f.push_back(member("wheel_torque_applied_Nm", "N m (over the last step)", w, &SS::wheel_torque_applied_Nm));
  f.push_back(member("joint_torque_applied_Nm", "N m (over the last step)", n, &SS::joint_torque_applied_Nm));
  f.push_back(member("wheel_torque_saturated", "0 or 1", w, &SS::wheel_torque_saturated));
  f.push_back(member("wheel_speed_saturated", "0 or 1", w, &SS::wheel_speed_saturated));
  f.push_back(member("joint_torque_saturated", "0 or 1", n, &SS::joint_torque_saturated));
  f.push_back(member("momentum_Ns", "N s (world)", 1, &SS::momentum_Ns));
  f.push_back(member("angular_momentum_Nms", "N m s (about the world origin)", 1, &SS::angular_momentum_Nms));
  f.push_back(member("momentum_scale_Ns", "N s", 1, &SS::momentum_scale_Ns));
  f.push_back(member("angular_momentum_scale_Nms", "N m s", 1, &SS::angular_momentum_scale_Nms));
  return f;
}

// A state before its fields are set: what no field carries (the sizes of what a field of width 0 leaves out, and the
// optional parts' flags).
inline void initState(plant::PlantState& s, const Dims& d) {
  s.wheel_angle_rad.assign(d.wheels, 0.0);
  s.wheel_rate_radps.assign(d.wheels, 0.0);
}
inline void initState(plant::SpatialPlantState& s, const Dims& d) {
  s.has_target = d.target;
  s.has_slosh = d.slosh;
  s.has_panel = d.panel_nodes > 0;
}

// The table of a state type.
inline std::vector<StateField> fieldsOf(const Dims& d, const plant::PlantState*) { return stateFields(d); }
inline SpatialFields fieldsOf(const Dims& d, const plant::SpatialPlantState*) { return spatialStateFields(d); }
template <typename State>
std::vector<StateFieldOf<State>> fieldsOf(const Dims& d) {
  return fieldsOf(d, static_cast<const State*>(nullptr));
}

}  // namespace ccsim::log::detail
