// joint_pd on a spatial system (engine/control/src/spatial_joint_pd.cpp) on hand-made readings: its gain inertias
// against the bodies' own mass properties (the locked system's inertia about its CoM summed body by body, the parallel
// axis theorem, not the model's mass matrix), the joint torques of the law's formula on the path's first and middle
// ticks, and the wheel torques making the base torque it asks for (−A τ = −J_b (ω_n² e + 2ζω_n ω)).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/control/spatial_joint_pd.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

scenario::Scenario sevenJoint() {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/spatial_7joint.yaml",
                                {{"controller.law=joint_pd"},
                                 {"trajectory.joint_goal_deg=[30, 40, -20, 60, 10, -30, 20]"},
                                 {"system.spatial.initial.joint_angles_deg=[10, 20, 30, -40, 50, 60, -70]"},
                                 {"conditions.ideal=true"}})
      .scenario;
}

ports::SpatialSensorReadings atRest(const scenario::Scenario& s) {
  ports::SpatialSensorReadings r;
  r.wheel_rate_radps.assign(s.system.spatial.wheels.size(), 0.0);
  r.joint_angle_rad = s.system.spatial.initial.joint_angles_rad;
  r.joint_rate_radps.assign(r.joint_angle_rad.size(), 0.0);
  return r;
}

Eigen::Matrix3d skewSquare(const Eigen::Vector3d& r) { return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose(); }

}  // namespace

// J_b: every body's inertia (base, wheels, links) turned into W and moved to the system's CoM, from the bodies' frames
// of the model's forward kinematics at the initial configuration (the base turned by ZYX 10°, −20°, 30°, so that W
// and the base's axes differ), less each wheel's spin inertia about its axis (a wheel spins freely: the base does
// not carry it); to rounding (1e-12 of its norm). Without that subtraction it differs by the wheels' spin tensor (trace
// 0.08 kg m²), far past the bound.
TEST(SpatialJointPd, TheAttitudeInertiaIsTheSystemsAboutItsComWithTheWheelsFree) {
  auto s = sevenJoint();
  s.system.spatial.initial.base_rpy_rad = {10 * M_PI / 180, -20 * M_PI / 180, 30 * M_PI / 180};
  const model::Model m = model::Model::build(model::describe(model::believedSystem(s)));
  const auto pd = control::makeSpatialJointPd(s);
  model::Data d(m);
  model::State st;
  const auto& rpy = s.system.spatial.initial.base_rpy_rad;
  const Eigen::Matrix3d R_WB = model::rotationZyx(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]));
  st.q_WB = Eigen::Quaterniond(R_WB);
  st.q_rw.setZero(m.nWheels());
  st.qd_rw.setZero(m.nWheels());
  st.q = Eigen::Map<const Eigen::VectorXd>(s.system.spatial.initial.joint_angles_rad.data(), m.nJoints());
  st.qd.setZero(m.nJoints());
  model::forwardKinematics(m, d, st);
  const model::Description& desc = m.description();
  struct Body { double mass; Eigen::Vector3d c; Eigen::Matrix3d I_W; };
  std::vector<Body> bodies;
  bodies.push_back({desc.base.mass_kg, Eigen::Vector3d::Zero(), R_WB * desc.base.inertia_kgm2 * R_WB.transpose()});
  Eigen::Matrix3d spin = Eigen::Matrix3d::Zero();  // the wheels' spin inertias about their axes, W
  for (std::size_t k = 0; k < desc.wheels.size(); ++k) {
    const auto& w = desc.wheels[k];
    const Eigen::Vector3d a = R_WB * w.axis_B.normalized();
    const Eigen::Matrix3d I = w.spin_inertia_kgm2 * a * a.transpose() +
                              w.transverse_inertia_kgm2 * (Eigen::Matrix3d::Identity() - a * a.transpose());
    bodies.push_back({w.mass_kg, R_WB * w.position_B, I});
    spin += w.spin_inertia_kgm2 * a * a.transpose();
  }
  for (std::size_t i = 0; i < desc.links.size(); ++i) {
    const Eigen::Matrix3d R = d.T_WL[i].linear();
    bodies.push_back({desc.links[i].inertia.mass_kg, d.p_W_com[i], R * desc.links[i].inertia.inertia_kgm2 * R.transpose()});
  }
  double M = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& b : bodies) {
    M += b.mass;
    c += b.mass * b.c;
  }
  c /= M;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (const auto& b : bodies) J += b.I_W + b.mass * skewSquare(b.c - c);
  J -= spin;
  EXPECT_LT((pd->attitudeInertia() - J).norm(), 1e-12 * J.norm()) << pd->attitudeInertia() << "\n\n" << J;
}

// The joint torques are the formula's: at the path's start S = Ṡ = S̈ = 0 and the joints at rest on their path, so 0;
// halfway through (S = 1/2, Ṡ = 15/(8T), S̈ = 0) with the joints still where they started, J_i (2ζω_n q̇_d + ω_n² (q_d
// − q)) from each joint's span; J_i is M_q(i, i), positive.
TEST(SpatialJointPd, TheJointTorquesAreTheLawsFormula) {
  const auto s = sevenJoint();
  const auto pd = control::makeSpatialJointPd(s);
  ports::SpatialSensorReadings r = atRest(s);
  ports::ActuatorCommand cmd;
  r.t_s = s.trajectory.start_s;
  pd->update(r, true, cmd);
  ASSERT_EQ(cmd.joint_torque_Nm.size(), 7u);
  for (double t : cmd.joint_torque_Nm) EXPECT_NEAR(t, 0.0, 1e-15);
  for (double t : cmd.wheel_torque_Nm) EXPECT_NEAR(t, 0.0, 1e-15);  // no attitude error, no rate
  const double T = s.trajectory.duration_s, wn = s.controller.joint_pd.natural_frequency_radps;
  const double zeta = s.controller.joint_pd.damping_ratio;
  r.t_s = s.trajectory.start_s + T / 2;
  pd->update(r, false, cmd);
  for (std::size_t i = 0; i < 7; ++i) {
    const double span = s.trajectory.joint_goal_rad[i] - s.system.spatial.initial.joint_angles_rad[i];
    const double J = pd->jointInertias()(static_cast<Eigen::Index>(i));
    EXPECT_GT(J, 0);
    const double want = J * (2 * zeta * wn * 15.0 / (8 * T) * span + wn * wn * span / 2);
    EXPECT_NEAR(cmd.joint_torque_Nm[i], want, 1e-12 * std::fabs(want)) << i;
    EXPECT_NEAR(pd->targets().q_d(static_cast<Eigen::Index>(i)),
                s.system.spatial.initial.joint_angles_rad[i] + span / 2, 1e-15);
  }
}

// With the base turned by 0.01 rad about a skew axis and turning at 0.002 rad/s (gyro, base axes) from the attitude
// held at the first tick, the wheels' reaction −Σ τ_k a_k (a_k the axes in W) is the base torque the law asks for,
// −J_b (ω_n² e + 2ζω_n ω), to 1e-12 of it; the wheel torques are held until the next spacecraft tick.
TEST(SpatialJointPd, TheWheelsMakeTheBaseTorqueTheAttitudeLoopAsksFor) {
  const auto s = sevenJoint();
  const model::Model m = model::Model::build(model::describe(model::believedSystem(s)));
  const auto pd = control::makeSpatialJointPd(s);
  ports::SpatialSensorReadings r = atRest(s);
  ports::ActuatorCommand cmd;
  pd->update(r, true, cmd);  // holds the identity attitude
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.01, axis));
  r.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d w_B(0.002, -0.001, 0.0015);
  r.base_rate_B_radps = {w_B.x(), w_B.y(), w_B.z()};
  r.t_s = 0.5;
  pd->update(r, true, cmd);
  const double wn = s.controller.attitude.natural_frequency_radps, zeta = s.controller.attitude.damping_ratio;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d wanted = -pd->attitudeInertia() * (wn * wn * 0.01 * axis + 2 * zeta * wn * (R * w_B));
  EXPECT_LT((pd->targets().e_base - 0.01 * axis).norm(), 1e-15);
  Eigen::Vector3d made = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < cmd.wheel_torque_Nm.size(); ++k)
    made -= cmd.wheel_torque_Nm[k] * (R * m.description().wheels[k].axis_B.normalized());
  EXPECT_LT((made - wanted).norm(), 1e-12 * wanted.norm()) << made.transpose() << " vs " << wanted.transpose();
  const std::vector<double> held = cmd.wheel_torque_Nm;
  r.base_rate_B_radps = {0, 0, 0};
  pd->update(r, false, cmd);
  EXPECT_EQ(cmd.wheel_torque_Nm, held);
}
