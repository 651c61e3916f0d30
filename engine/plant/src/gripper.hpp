#pragma once
// The gripper at the EE (Description::gripper; docs/plant.md "Gripper"): latched close command, linear closure over
// closing_time_s, the capture-envelope test at closure, and the grasp as a Bullet multibody fixed constraint
// between the chaser's last arm link and the target's base, with its force and moment on the target read back
// from the solver's applied impulses. Internal to engine/plant (Bullet stays behind plant.hpp).
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <memory>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/description.hpp"

namespace ccsim::plant {

class Gripper {
 public:
  enum class State { open = 0, closing = 1, holding = 2, missed = 3 };

  // The chaser's `link` is the last arm link (the EE's); the target is the free target multibody. Both outlive the
  // gripper, and so does the world (the plant's members are declared in that order).
  // The fixture's point and normal (into the target) are in the target's base frame (Bullet's, at its CoM).
  Gripper(const GripperDescription& cfg, const btVector3& fixture_point_T, const btVector3& fixture_normal_T,
          double step_s, btMultiBodyDynamicsWorld& world, btMultiBody& chaser, int link, btMultiBody& target);
  ~Gripper();
  Gripper(const Gripper&) = delete;
  Gripper& operator=(const Gripper&) = delete;

  // The controller's close command at plant step `step`. Latched: true while open starts closing (returns true:
  // the state changed); anything else is ignored.
  bool command(bool close, long step);

  // Before a step while holding: the constraint rows' geometry, as Bullet builds them from the pre-step pose.
  void beforeStep();

  // After step `step`, with the chaser's link kinematics of that step (the EE tip and axis in W): the force and
  // moment of this step's constraint solve (holding), the closure, and at closure 1 the envelope test and, inside
  // it, the constraint. Returns true when the constraint was added in this call: from the next step on the plant
  // must step through the world (the direct path does not solve constraints).
  bool afterStep(long step, const btVector3& tip_W, const btVector3& axis_W, const btQuaternion& link_world_to_local,
                 const btVector3& link_origin_W);

  bool holding() const { return state_ == State::holding; }
  State state() const { return state_; }
  double closure() const { return closure_; }
  double graspTime_s() const { return grasp_step_ >= 0 ? static_cast<double>(grasp_step_) * step_s_ : -1; }
  // This step's constraint force and moment (about its CoM) on the target, W; zero unless holding.
  const btVector3& forceOnTarget() const { return force_on_target_; }
  const btVector3& torqueOnTarget() const { return torque_on_target_; }
  void read(PlantState& s) const;  // the planar plant's state

 private:
  void attach(const btVector3& tip_W, const btQuaternion& link_world_to_local, const btVector3& link_origin_W);

  GripperDescription cfg_;
  btVector3 contact_point_T_, contact_normal_T_;  // target frame
  double step_s_;
  long closing_steps_;  // closing_time_s in whole plant steps (at least 1)
  btMultiBodyDynamicsWorld& world_;
  btMultiBody& chaser_;
  int link_;
  btMultiBody& target_;

  State state_ = State::open;
  long close_step_ = -1;   // the step the command arrived at
  double closure_ = 0;
  long grasp_step_ = -1;

  // The grasp. Bullet's island manager hands a multibody constraint to the solver only through the islands of its
  // bodies' colliders (btMultiBodyFixedConstraint::getIslandIdA/B; -1 without one, and such a constraint is never
  // solved), so the last link and the target's base get colliders, in the world with an empty collision mask.
  std::unique_ptr<btSphereShape> collider_shape_;
  std::unique_ptr<btMultiBodyLinkCollider> link_collider_, target_collider_;
  std::unique_ptr<btMultiBodyFixedConstraint> constraint_;
  // Row geometry of the step being solved: the angular rows' axes (W) and the pivot on the target from its CoM.
  btVector3 row_axis_[3];
  btVector3 pivot_from_target_com_{0, 0, 0};
  // This step's constraint force and moment (about the CoM) on the target, W.
  btVector3 force_on_target_{0, 0, 0}, torque_on_target_{0, 0, 0};
};

}  // namespace ccsim::plant
