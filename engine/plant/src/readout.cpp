// The plant's state read out of Bullet, and the rigid chaser's mass matrix.
#include "bullet_mass_matrix.hpp"
#include "plant_impl.hpp"

namespace ccsim::plant {

// Adds one body's momentum (CoM velocity v, rate w, position r) to the totals.
void Plant::Impl::addMomentum(PlantState& s, double m, double inertia, const btVector3& r, const btVector3& v, double w) {
  s.momentum_Ns[0] += m * v.x();
  s.momentum_Ns[1] += m * v.y();
  const double orbital = m * (r.x() * v.y() - r.y() * v.x());
  s.angular_momentum_z_Nms += orbital + inertia * w;
  s.momentum_scale_Ns += m * std::hypot(v.x(), v.y());
  s.angular_momentum_scale_Nms += std::fabs(orbital) + std::fabs(inertia * w);
}

// The link velocities in their own frames, computed once a step and only when something needs them (the
// contact, when the tip is at the target; the state, when it is read).
void Plant::Impl::linkVelocities() const {
  if (velocities_fresh) return;
  const int n_links = chaser->getNumLinks();
  omega_local.resize(static_cast<std::size_t>(n_links + 1));
  vel_local.resize(static_cast<std::size_t>(n_links + 1));
  chaser->compTreeLinkVelocities(omega_local.data(), vel_local.data());
  velocities_fresh = true;
}

// On demand (Plant::state()): everything else of the true state, from the kinematics of this step.
void Plant::Impl::readState(PlantState& s) const {
  s.t_s = static_cast<double>(steps) * desc.step_s;
  const btVector3 pb = chaser->getBasePos();
  s.base.position_m = {pb.x(), pb.y()};
  s.base.angle_rad = planarAngle(chaser->getWorldToBaseRot());
  const btVector3 vb = chaser->getBaseVel();
  s.base_velocity_mps = {vb.x(), vb.y()};
  s.base_rate_radps = chaser->getBaseOmega().z();
  s.wheel_angle_rad.resize(n_wheels);
  s.wheel_rate_radps.resize(n_wheels);
  for (int w = 0; w < n_wheels; ++w) {
    s.wheel_angle_rad[w] = chaser->getJointPos(w);
    s.wheel_rate_radps[w] = chaser->getJointVel(w);
  }
  s.joint_angle_rad.resize(n_joints);
  s.joint_rate_radps.resize(n_joints);
  s.link_com.resize(n_joints);
  const int n_links = chaser->getNumLinks();
  linkVelocities();

  s.momentum_Ns = {0, 0};
  s.angular_momentum_z_Nms = 0;
  s.momentum_scale_Ns = 0;
  s.angular_momentum_scale_Nms = 0;
  addMomentum(s, chaser->getBaseMass(), chaser->getBaseInertia().z(), pb, vb, s.base_rate_radps);
  for (int i = 0; i < n_links; ++i) {
    const btQuaternion local_to_world = world_to_local[i + 1].inverse();
    const btVector3 v = quatRotate(local_to_world, vel_local[i + 1]);
    const btVector3 w = quatRotate(local_to_world, omega_local[i + 1]);
    addMomentum(s, chaser->getLinkMass(i), chaser->getLinkInertia(i).z(), local_origin[i + 1], v, w.z());
  }
  for (int j = 0; j < n_joints; ++j) {
    const int link = n_wheels + j;
    s.joint_angle_rad[j] = chaser->getJointPos(link);
    s.joint_rate_radps[j] = chaser->getJointVel(link);
    const btVector3& o = local_origin[link + 1];
    s.link_com[j] = Pose2{{o.x(), o.y()}, planarAngle(world_to_local[link + 1])};
  }
  s.ee = eePose();

  if (slosh_on) {
    s.slosh_displacement_m = {chaser->getJointPos(slosh_x), chaser->getJointPos(slosh_x + 1)};
    s.slosh_velocity_mps = {chaser->getJointVel(slosh_x), chaser->getJointVel(slosh_x + 1)};
  }
  if (panel) readPanel(s, pb, s.base.angle_rad);

  const btVector3 pt = target->getBasePos();
  const btVector3 vt = target->getBaseVel();
  s.target.position_m = {pt.x(), pt.y()};
  s.target.angle_rad = planarAngle(target->getWorldToBaseRot());
  s.target_velocity_mps = {vt.x(), vt.y()};
  s.target_rate_radps = target->getBaseOmega().z();
  addMomentum(s, target->getBaseMass(), target->getBaseInertia().z(), pt, vt, s.target_rate_radps);
  s.contact_force_N = contact_force_N;
  s.contact_force_W_N = {-contact_force_on_ee.x(), -contact_force_on_ee.y()};  // EE on target
  s.contact_point_W_m = contact_force_N > 0 ? std::array<double, 2>{contact_point_W.x(), contact_point_W.y()}
                                            : std::array<double, 2>{NAN, NAN};
  if (gripper) gripper->read(s);
  actuators.read(s);
  if (brakes) brakes->read(s);
}

// Bullet's M (bullet_mass_matrix.hpp), reordered to the model's v_q.
std::vector<double> Plant::Impl::massMatrix() {
  if (slosh_on || panel) throw std::logic_error("plant: massMatrix() covers the rigid chaser only (slosh and panel off)");
  const int n_dof = chaser->getNumDofs();
  // Model ordering [v_x, v_y, ω_z, wheels, joints] from Bullet's [ω_x, ω_y, ω_z, v_x, v_y, v_z, dofs].
  std::vector<int> index = {3, 4, 2};
  for (int k = 0; k < n_dof; ++k) index.push_back(6 + k);
  return detail::reorder(detail::bulletMassMatrix(*chaser), 6 + n_dof, index);
}

}  // namespace ccsim::plant
