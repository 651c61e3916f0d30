// The spatial plant's state, read out of Bullet (docs/plant.md, "The spatial plant").
#include "spatial_plant_impl.hpp"

namespace ccsim::plant {

using namespace spatial;

// The drives' applied torques and flags, the gripper, the brakes, and the contact's force, point and moment about the
// EE.
void SpatialPlant::Impl::readDrivesGripperContact(SpatialPlantState& s) const {
  s.wheel_torque_applied_Nm = drives->wheelApplied();
  s.joint_torque_applied_Nm = drives->jointApplied();
  s.wheel_torque_saturated = drives->wheelSaturated();
  s.wheel_speed_saturated = drives->wheelSpeedSaturated();
  s.joint_torque_saturated = drives->jointSaturated();
  if (gripper) {
    s.gripper_state = static_cast<int>(gripper->state());
    s.gripper_closure = gripper->closure();
    s.grasp_time_s = gripper->graspTime_s();
    const btVector3 &f = gripper->forceOnTarget(), &t = gripper->torqueOnTarget();
    s.grasp_force_W_N = {f.x(), f.y(), f.z()};
    s.grasp_torque_Nm = {t.x(), t.y(), t.z()};
  }
  if (brakes) {
    s.brake_state = static_cast<int>(brakes->state());
    s.brake_engaged_time_s = brakes->engagedTime_s();
  }
  if (in_contact) {
    const btVector3& f = force_on_ee;
    s.contact_force_N = f.dot(contact_normal);
    s.contact_force_W_N = {-f.x(), -f.y(), -f.z()};  // EE on target: minus the force on the EE
    s.contact_point_W_m = {contact_point.x(), contact_point.y(), contact_point.z()};
    // About the EE point: the lever from it to where the force acts.
    const btVector3 lever = contact_point - btVector3(s.ee.position_m[0], s.ee.position_m[1], s.ee.position_m[2]);
    const btVector3 moment = lever.cross(-f);
    s.contact_moment_W_Nm = {moment.x(), moment.y(), moment.z()};
  }
}

SpatialPlantState SpatialPlant::state() const {
  const Impl& m = *impl_;
  btMultiBody& mb = *m.mb;
  SpatialPlantState s;
  s.t_s = time_s();
  const int n = mb.getNumLinks();
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(n + 1);
  local_origin.resize(n + 1, btVector3(0, 0, 0));  // a filled value: btVector3() is uninitialised
  mb.forwardKinematics(world_to_local, local_origin);
  std::vector<btVector3> omega(static_cast<std::size_t>(n + 1)), vel(static_cast<std::size_t>(n + 1));
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  // Body b's principal frame in W (index 0: the base, k + 1: Bullet link k), its CoM and its velocities in W.
  auto R_WC = [&](int b) { return Eigen::Matrix3d(eig(world_to_local[b]).transpose()); };
  auto com = [&](int b) { return eig(local_origin[b]); };
  auto omegaW = [&](int b) { return Eigen::Vector3d(R_WC(b) * eig(omega[static_cast<std::size_t>(b)])); };
  auto velW = [&](int b) { return Eigen::Vector3d(R_WC(b) * eig(vel[static_cast<std::size_t>(b)])); };
  const Eigen::Matrix3d R_WB = R_WC(0) * m.base.Q.transpose();
  s.base = pose(com(0), R_WB);
  const Eigen::Vector3d vb = velW(0), wb = omegaW(0);
  s.base_velocity_mps = {vb.x(), vb.y(), vb.z()};
  s.base_angular_velocity_W_radps = {wb.x(), wb.y(), wb.z()};
  for (int k = 0; k < m.nw; ++k) {
    s.wheel_angle_rad.push_back(mb.getJointPos(k));
    s.wheel_rate_radps.push_back(mb.getJointVel(k));
  }
  Eigen::Matrix3d R_WL = R_WB;
  Eigen::Vector3d p_L = com(0);
  for (int i = 0; i < m.nj; ++i) {
    const int b = m.nw + i + 1;
    s.joint_angle_rad.push_back(mb.getJointPos(m.nw + i));
    s.joint_rate_radps.push_back(mb.getJointVel(m.nw + i));
    const BodyFrame& f = m.links[static_cast<std::size_t>(i)];
    R_WL = R_WC(b) * f.Q.transpose();        // the link frame from its principal frame
    p_L = com(b) - R_WL * f.com;             // its origin (the joint) from its CoM
    s.link.push_back(pose(p_L, R_WL));
  }
  s.ee = pose(p_L + R_WL * v3(m.d.ee_position_last_m), R_WL * m3(m.d.ee_rotation_last));
  // Momentum, body by body, with the masses Bullet integrates (a massless wheel's placeholder taken from the base) and
  // the bodies' tensors.
  Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
  auto add = [&](double mass, const Eigen::Matrix3d& I_W, const Eigen::Vector3d& c, const Eigen::Vector3d& v,
                 const Eigen::Vector3d& w) {
    const Eigen::Vector3d p = mass * v, orbital = c.cross(p), spin = I_W * w;
    s.kinetic_energy_J += 0.5 * mass * v.squaredNorm() + 0.5 * w.dot(I_W * w);
    P += p;
    L += orbital + spin;
    s.momentum_scale_Ns += p.norm();
    s.angular_momentum_scale_Nms += orbital.norm() + spin.norm();
  };
  add(mb.getBaseMass(), R_WB * m.base.inertia * R_WB.transpose(), com(0), vb, wb);
  for (int k = 0; k < m.nw; ++k) {
    const Eigen::Matrix3d R_WW = R_WC(k + 1);  // the wheel's frame is its principal frame
    const auto& w = m.d.wheels[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d I_W =
        R_WW * Eigen::Vector3d(transverse(w), transverse(w), w.spin_inertia_kgm2).asDiagonal() * R_WW.transpose();
    add(mb.getLinkMass(k), I_W, com(k + 1), velW(k + 1), omegaW(k + 1));
  }
  for (int i = 0; i < m.nj; ++i) {
    const int b = m.nw + i + 1;
    const BodyFrame& f = m.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d R_WLi = R_WC(b) * f.Q.transpose();
    add(f.mass, R_WLi * f.inertia * R_WLi.transpose(), com(b), velW(b), omegaW(b));
  }
  if (m.d.slosh) {  // the carriages' placeholders and the point mass (no rotational inertia)
    s.has_slosh = true;
    for (int a = 0; a < 3; ++a) {
      const int k = m.nw + m.nj + a;
      s.slosh_displacement_m[static_cast<std::size_t>(a)] = mb.getJointPos(k);
      s.slosh_velocity_mps[static_cast<std::size_t>(a)] = mb.getJointVel(k);
      add(mb.getLinkMass(k), Eigen::Matrix3d::Zero(), com(k + 1), velW(k + 1), omegaW(k + 1));
      s.slosh_potential_J += 0.5 * m.d.slosh->stiffness_Npm * mb.getJointPos(k) * mb.getJointPos(k);
    }
  }
  if (m.panel)  // its nodes as point masses
    m.panel->read(s, R_WB, com(0), [&](double mass, const Eigen::Vector3d& c, const Eigen::Vector3d& v) {
      add(mass, Eigen::Matrix3d::Zero(), c, v, Eigen::Vector3d::Zero());
    });
  if (m.target) {
    const btMultiBody& t = *m.target;
    const Eigen::Matrix3d R_WT = eig(t.getWorldToBaseRot()).transpose() * m.target_frame.Q.transpose();
    const Eigen::Vector3d c = eig(t.getBasePos()), v = eig(t.getBaseVel()), w = eig(t.getBaseOmega());
    s.has_target = true;
    s.target = pose(c, R_WT);
    s.target_velocity_mps = {v.x(), v.y(), v.z()};
    s.target_angular_velocity_W_radps = {w.x(), w.y(), w.z()};
    add(t.getBaseMass(), R_WT * m.target_frame.inertia * R_WT.transpose(), c, v, w);
  }
  m.readDrivesGripperContact(s);
  s.momentum_Ns = {P.x(), P.y(), P.z()};
  s.angular_momentum_Nms = {L.x(), L.y(), L.z()};
  return s;
}

}  // namespace ccsim::plant
