#pragma once
// What the spatial plant's tests share: the test systems, the plant's state as the model's State, rotations.
#include <Eigen/Geometry>
#include <string>

#include "ccsim/model/model.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/load.hpp"

namespace ccsim::test {

// A scenario of the repository (a path below CCSIM_SOURCE_DIR).
inline scenario::Scenario repoScenario(const std::string& path) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/" + path).scenario;
}

inline scenario::Scenario spatialScenario() { return repoScenario("scenarios/tests/spatial_7joint.yaml"); }

// The scenario's chaser in a configuration off every symmetry: the base turned about a skew axis, every joint bent,
// everything moving (the spatial_7joint system's 4 wheels and 7 joints).
inline plant::SpatialDescription moving(const scenario::Scenario& s) {
  plant::SpatialDescription d = plant::describeSpatial(s);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  d.initial.base_position_m = {0.2, -0.1, 0.3};
  d.initial.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  d.initial.base_velocity_mps = {0.01, -0.02, 0.005};
  d.initial.base_angular_velocity_W_radps = {0.02, 0.01, -0.03};
  d.initial.wheel_rate_radps = {20, -15, 10, 5};
  d.initial.joint_angle_rad = {0.3, -0.6, 0.4, 0.9, -0.2, 0.5, 0.1};
  d.initial.joint_rate_radps = {0.1, -0.05, 0.08, 0.02, -0.1, 0.06, 0.2};
  return d;
}

inline Eigen::Vector3d vec3(const plant::Vec3& v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d rotation(const plant::Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
}

// The plant's true state in the model's terms (the same frames: B at the base CoM, rates relative to the base).
inline model::State modelState(const plant::SpatialPlantState& st) {
  model::State x;
  x.p_WB = vec3(st.base.position_m);
  x.q_WB = Eigen::Quaterniond(st.base.orientation[0], st.base.orientation[1], st.base.orientation[2],
                              st.base.orientation[3]);
  x.v_WB = vec3(st.base_velocity_mps);
  x.omega_W = vec3(st.base_angular_velocity_W_radps);
  auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  x.q_rw = vec(st.wheel_angle_rad);
  x.qd_rw = vec(st.wheel_rate_radps);
  x.q = vec(st.joint_angle_rad);
  x.qd = vec(st.joint_rate_radps);
  return x;
}

}  // namespace ccsim::test
