// The EE tip and the compliant contact with the target (a spring-damper on the deepest point).
#include "plant_impl.hpp"

namespace ccsim::plant {

// The last link's axis (its +y) in W, and the EE: l_n beyond the link's CoM along it. One formula for the contact's
// tip and the state's EE.
btVector3 Plant::Impl::eeAxis() const {
  const int link = n_wheels + n_joints - 1;
  return quatRotate(world_to_local[link + 1].inverse(), btVector3(0, 1, 0));
}

btVector3 Plant::Impl::eePoint() const {
  const int link = n_wheels + n_joints - 1;
  return local_origin[link + 1] + btScalar(desc.arm.links.back().com_to_next_m) * eeAxis();
}

// The EE pose; its angle is the link axis from world x.
Pose2 Plant::Impl::eePose() const {
  const int link = n_wheels + n_joints - 1;
  const btVector3 ee = eePoint();
  return Pose2{{ee.x(), ee.y()}, wrap(planarAngle(world_to_local[link + 1]) + M_PI / 2)};
}

// The paper's spring-damper normal force F = k_e δ + b_e δ̇ while δ > 0, never pulling, from Bullet's
// collision detection on the current state. Sets the force applied before the next step.
void Plant::Impl::computeContact() {
  const int last = n_wheels + n_joints - 1;
  const btQuaternion link_to_world = world_to_local[last + 1].inverse();
  const btVector3 axis = eeAxis();
  // The tip sphere's centre: kTipRadius_m short of the EE.
  tip_object.setWorldTransform(btTransform(link_to_world, eePoint() - btScalar(kTipRadius_m) * axis));
  target_object.setWorldTransform(btTransform(target->getWorldToBaseRot().inverse(), target->getBasePos()));
  in_contact = false;
  contact_force_N = 0;
  contact_force_on_ee = btVector3(0, 0, 0);
  // The tip sphere clear of the target's box (its sharp corners: Bullet's box with its margin lies inside
  // them): no penetration is possible, and the narrow phase would report none. The 1 µm allowance is far above
  // GJK's distance error at these sizes, and small enough that the ideal cases' held tip, which stays within a
  // millimetre of the receding target for seconds, skips the narrow phase there (a 1 mm allowance runs GJK at each
  // such step: 8 % of fig5a's plant time). Most steps of a run are approach or separation steps.
  const btVector3 local = target_object.getWorldTransform().invXform(tip_object.getWorldTransform().getOrigin());
  const btVector3& half = target_half_extents_m;
  const btVector3 outside(std::max(std::fabs(local.x()) - half.x(), btScalar(0)),
                          std::max(std::fabs(local.y()) - half.y(), btScalar(0)),
                          std::max(std::fabs(local.z()) - half.z(), btScalar(0)));
  if (!(outside.length() <= btScalar(kTipRadius_m + 1e-6))) return;  // also false for a non-finite state
  DeepestPoint hit;
  hit.ee_object = &tip_object;
  world->contactPairTest(&tip_object, &target_object, hit);
  if (!hit.found) return;
  const btVector3 n = hit.normal_on_b;  // from the target towards the EE
  const btVector3 p = (hit.on_a + hit.on_b) * btScalar(0.5);
  // Velocities of the contact point on each body.
  linkVelocities();
  const btVector3 v_ee = quatRotate(link_to_world, vel_local[last + 1]) +
                         quatRotate(link_to_world, omega_local[last + 1]).cross(p - local_origin[last + 1]);
  const btVector3 v_t = target->getBaseVel() + target->getBaseOmega().cross(p - target->getBasePos());
  const double depth = -hit.distance;
  const double depth_rate = -(v_ee - v_t).dot(n);
  const auto& c = desc.contact;
  const double f = std::max(0.0, c.stiffness_Npm * depth + c.damping_Nspm * depth_rate);
  if (f <= 0) return;
  in_contact = true;
  contact_point_W = p;
  contact_force_on_ee = btScalar(f) * n;
  contact_force_N = f;
}

// Every step: the chaser's link frames (the contact needs the EE's), then the contact. The link velocities
// follow on first use (linkVelocities).
void Plant::Impl::kinematicsAndContact() {
  const int n_links = chaser->getNumLinks();
  world_to_local.resize(n_links + 1, btQuaternion::getIdentity());
  local_origin.resize(n_links + 1, btVector3(0, 0, 0));
  chaser->forwardKinematics(world_to_local, local_origin);
  velocities_fresh = false;
  computeContact();
}

}  // namespace ccsim::plant
