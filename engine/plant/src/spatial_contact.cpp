// The spatial plant's EE, its contact with the target and its gripper (docs/plant.md, "The spatial plant").
#include "spatial_plant_impl.hpp"

#include <algorithm>

#include "deepest_point.hpp"

namespace ccsim::plant {

using namespace spatial;

SpatialPlant::Impl::Ee SpatialPlant::Impl::ee() const {
  const int last = nw + nj - 1;
  Ee e;
  e.com = eig(fk_o[last + 1]);
  e.R_WL = eig(fk_q[last + 1]).transpose() * links.back().Q.transpose();
  e.p_L = e.com - e.R_WL * links.back().com;
  e.p_E = e.p_L + e.R_WL * v3(d.ee_position_last_m);
  e.R_WE = e.R_WL * m3(d.ee_rotation_last);
  return e;
}

// The contact force for the state after the last step: the tip sphere (its centre kSpatialTipRadius_m short of the
// EE point along the EE's +z) against the target's box, the spring-damper on the depth and its rate at the deepest
// point, never pulling.
void SpatialPlant::Impl::computeContact() {
  in_contact = false;
  force_on_ee.setValue(0, 0, 0);
  if (!target) return;
  fk_q.resize(mb->getNumLinks() + 1);
  fk_o.resize(mb->getNumLinks() + 1);
  mb->forwardKinematics(fk_q, fk_o);
  const Ee e = ee();
  const Eigen::Vector3d z = e.R_WE.col(2);
  tip_object.setWorldTransform(btTransform(btQuaternion::getIdentity(), bt(Eigen::Vector3d(e.p_E - kSpatialTipRadius_m * z))));
  // The box is in the target's own axes T, not its principal frame: R_WT = R_WC Qᵀ.
  const Eigen::Matrix3d R_WT = eig(target->getWorldToBaseRot()).transpose() * target_frame.Q.transpose();
  box_object.setWorldTransform(btTransform(btRotation(R_WT), target->getBasePos()));
  DeepestPoint hit;
  hit.ee_object = &tip_object;
  world.contactPairTest(&tip_object, &box_object, hit);
  if (!hit.found) return;
  const Eigen::Vector3d n = eig(hit.normal_on_b);  // from the target towards the EE
  const Eigen::Vector3d p = 0.5 * (eig(hit.on_a) + eig(hit.on_b));
  // The contact point's velocity on the last link and on the target.
  const int last = nw + nj - 1;
  omega.resize(static_cast<std::size_t>(mb->getNumLinks() + 1));  // no allocation after the first contact
  vel.resize(omega.size());
  mb->compTreeLinkVelocities(omega.data(), vel.data());
  const Eigen::Matrix3d R_WC = eig(fk_q[last + 1]).transpose();
  const Eigen::Vector3d w_link = R_WC * eig(omega[static_cast<std::size_t>(last + 1)]);
  const Eigen::Vector3d v_link = R_WC * eig(vel[static_cast<std::size_t>(last + 1)]) + w_link.cross(p - e.com);
  const Eigen::Vector3d v_t = eig(target->getBaseVel()) + eig(target->getBaseOmega()).cross(p - eig(target->getBasePos()));
  const Eigen::Vector3d v_rel = v_link - v_t;  // the EE's contact point relative to the target's
  const double depth = -hit.distance, depth_rate = -v_rel.dot(n);
  const double f = std::max(0.0, d.contact.stiffness_Npm * depth + d.contact.damping_Nspm * depth_rate);
  if (!(f > 0)) return;
  in_contact = true;
  contact_normal = bt(n);
  // Coulomb friction against the EE's sliding on the face: μ f, along minus the tangential velocity (linear below
  // kStictionSpeed_mps).
  Eigen::Vector3d force = f * n;
  const Eigen::Vector3d slide = v_rel - v_rel.dot(n) * n;
  if (d.friction > 0 && slide.norm() > 0)
    force -= d.friction * f * std::min(1.0, slide.norm() / kStictionSpeed_mps) * slide.normalized();
  force_on_ee = bt(force);
  contact_point = bt(p);
}

// Equal and opposite at the contact point, each with its moment about its body's CoM (W).
void SpatialPlant::Impl::applyContact() {
  if (!in_contact) return;
  const int last = nw + nj - 1;
  const btVector3 c_link = fk_o[last + 1];
  mb->addLinkForce(last, force_on_ee);
  mb->addLinkTorque(last, (contact_point - c_link).cross(force_on_ee));
  target->addBaseForce(-force_on_ee);
  target->addBaseTorque((contact_point - target->getBasePos()).cross(-force_on_ee));
}

void SpatialPlant::Impl::buildGripper() {
  if (!d.gripper) return;
  if (!target) throw std::invalid_argument("spatial plant: a gripper needs a target");
  const auto& t = *d.target;
  const Eigen::Vector3d n = v3(t.fixture_normal).normalized();
  gripper = std::make_unique<Gripper>(*d.gripper, bt(Eigen::Vector3d(target_frame.Q.transpose() * v3(t.fixture_point_m))),
                                      bt(Eigen::Vector3d(target_frame.Q.transpose() * n)), d.step_s, world, *mb,
                                      nw + nj - 1, *target);
}

// After a step (with this step's kinematics from computeContact): the closure, the envelope test and the grasp.
void SpatialPlant::Impl::updateGripper() {
  if (!gripper) return;
  const Ee e = ee();
  const int last = nw + nj - 1;
  if (gripper->afterStep(steps, bt(e.p_E), bt(Eigen::Vector3d(e.R_WE.col(2))), fk_q[last + 1], fk_o[last + 1]))
    step_directly = false;
}

}  // namespace ccsim::plant
