// The spatial task-space laws (engine/control/src/spatial_task_law.cpp) on hand-made readings: the free-space path from
// the first tick's pose; in contact (the CCC) the contact target of eq. 63 in 3-D, the fixture point on a target that has
// turned and the EE's orientation carried with it, and F_des along the fixture's normal; the MBPD ignores the force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/control/spatial_task_law.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

scenario::Scenario contactCcc(const std::string& law) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/contact_ccc.yaml",
                                {{"controller.law=" + law}})
      .scenario;
}

ports::Quat quat(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Matrix3d rot(const ports::Quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix(); }

// Readings of the chaser at rest in the scenario's initial joints, the EE somewhere in front, the target as given.
ports::SpatialSensorReadings readings(const scenario::Scenario& s) {
  ports::SpatialSensorReadings r;
  r.wheel_rate_radps.assign(s.system.spatial.wheels.size(), 0.0);
  r.joint_angle_rad = s.system.spatial.initial.joint_angles_rad;
  r.joint_rate_radps.assign(r.joint_angle_rad.size(), 0.0);
  r.ee_position_m = {0.86, 0.44, 0.18};
  r.ee_orientation = quat(Eigen::Quaterniond(Eigen::AngleAxisd(2.9, Eigen::Vector3d(0.1, 0.2, 1).normalized())));
  r.has_target = true;
  r.target_position_m = s.system.spatial.target.position_m;
  r.target_orientation = quat(Eigen::Quaterniond(model::rotationZyx(Eigen::Vector3d(
      s.system.spatial.target.rpy_rad[0], s.system.spatial.target.rpy_rad[1], s.system.spatial.target.rpy_rad[2]))));
  return r;
}

}  // namespace

// Tick 1 in free space: the path starts at the measured pose (S(0) = 0) and the contact weight is 0. Tick 2 in contact:
// the target has turned by 0.3 rad about a skew axis and moved; the CCC's desired pose is then (w2 = 1 − 1e-12) the
// fixture point on the turned target, R_T1 p_fix + p_T1, and the EE's first orientation carried by the target's turn,
// R_T1 R_T0ᵀ R_E0 (to round-off: 1e-9); |F_des| = f_d w2.
TEST(SpatialTaskLaw, TheContactTargetIsTheFixtureOnTheTurnedTargetAndTheOrientationTurnsWithIt) {
  const auto s = contactCcc("ccc");
  auto law = control::makeSpatialController(s);
  ports::SpatialSensorReadings r = readings(s);
  ports::ActuatorCommand cmd;
  law->update(r, true, cmd);
  const auto& t = law->targets();
  EXPECT_EQ(t.contact_weight, 0.0);
  EXPECT_LT((t.ee_position_d - Eigen::Vector3d(r.ee_position_m.data())).norm(), 1e-15);
  const Eigen::Matrix3d R_E0 = rot(r.ee_orientation), R_T0 = rot(r.target_orientation);

  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.4, -1, 0.7).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R_T1 = turn * R_T0;
  r.t_s = 1e-3;
  r.target_orientation = quat(Eigen::Quaterniond(R_T1));
  r.target_position_m = {r.target_position_m[0] + 0.01, r.target_position_m[1] - 0.02, r.target_position_m[2]};
  r.target_angular_velocity_W_radps = {0.01, -0.02, 0.03};
  const Eigen::Vector3d n = R_T1 * Eigen::Vector3d(0, 0, 1);
  r.contact_force_W_N = {0.5 * n.x(), 0.5 * n.y(), 0.5 * n.z()};
  r.contact_force_N = 0.5;
  law->update(r, true, cmd);
  EXPECT_NEAR(t.contact_weight, 1.0, 1e-9);
  const Eigen::Vector3d fixture =
      Eigen::Vector3d(r.target_position_m.data()) + R_T1 * Eigen::Vector3d(0, 0, -0.1895);
  EXPECT_LT((t.ee_position_d - fixture).norm(), 1e-9);
  const Eigen::Matrix3d R_d = model::rotationZyx(t.ee_euler_d);
  EXPECT_LT((R_d - R_T1 * R_T0.transpose() * R_E0).norm(), 1e-9);
  EXPECT_NEAR(t.desired_force_N, s.controller.ccc.desired_force_N, 1e-9);
  for (double tau : cmd.joint_torque_Nm) EXPECT_TRUE(std::isfinite(tau));
}

// The MBPD has no contact phase and feeds no force back: the same readings with and without a measured force give the
// same torques, bit for bit, and its target stays on the path.
TEST(SpatialTaskLaw, TheMbpdIgnoresTheForce) {
  const auto s = contactCcc("mbpd");
  auto law = control::makeSpatialController(s), twin = control::makeSpatialController(s);
  ports::SpatialSensorReadings r = readings(s);
  ports::ActuatorCommand cmd, cmd_twin;
  law->update(r, true, cmd);
  twin->update(r, true, cmd_twin);
  r.t_s = 1e-3;
  twin->update(r, true, cmd_twin);
  r.contact_force_W_N = {0.3, 0.2, 0.1};
  r.contact_force_N = 0.374;
  law->update(r, true, cmd);
  EXPECT_EQ(cmd.joint_torque_Nm, cmd_twin.joint_torque_Nm);
  EXPECT_EQ(cmd.wheel_torque_Nm, cmd_twin.wheel_torque_Nm);
  EXPECT_EQ(law->targets().contact_weight, 0.0);
  EXPECT_EQ(law->targets().desired_force_N, 0.0);
  EXPECT_LT((law->targets().ee_position_d - Eigen::Vector3d(r.ee_position_m.data())).norm(), 1e-6);  // S(1 ms) ≈ 1e-8
}
