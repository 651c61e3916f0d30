#pragma once
// Joint brakes (Description::brakes; docs/plant.md "Joint brakes"): a latched engage command, engaged engage_time_s
// later (in whole plant steps), then one Bullet multibody joint motor per arm joint with zero target velocity and its
// impulse bounded by holding_torque_Nm * dt: a friction brake that holds the joint up to its holding torque and slips
// above it. The motors act between a link and its parent, so they are internal: the total momentum is unchanged.
// Internal to engine/plant (Bullet stays behind plant.hpp).
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/description.hpp"

namespace ccsim::plant {

class JointBrakes {
 public:
  enum class State { released = 0, engaging = 1, engaged = 2 };

  // The arm's joints are the chaser's links first_link .. first_link + n_joints - 1. The world and the chaser
  // outlive the brakes (declared after them in the plant).
  JointBrakes(const BrakesDescription& cfg, double step_s, btMultiBodyDynamicsWorld& world, btMultiBody& chaser,
              int first_link, int n_joints);
  ~JointBrakes();
  JointBrakes(const JointBrakes&) = delete;
  JointBrakes& operator=(const JointBrakes&) = delete;

  // The controller's command at plant step `step`. Latched: true while released starts engaging (returns true: the
  // state changed); anything else is ignored.
  bool command(bool engage, long step);

  // After step `step`: engages once engage_time_s has passed since the command. Returns true when the brakes were
  // added to the world in this call: from the next step on the plant must step through the world (the direct path
  // solves no constraints).
  bool afterStep(long step);

  bool engaged() const { return state_ == State::engaged; }
  State state() const { return state_; }
  double engagedTime_s() const { return engaged_step_ >= 0 ? static_cast<double>(engaged_step_) * step_s_ : -1; }
  void read(PlantState& s) const;

 private:
  void engage();

  BrakesDescription cfg_;
  double step_s_;
  long engage_steps_;  // engage_time_s in whole plant steps (at least 1)
  btMultiBodyDynamicsWorld& world_;
  btMultiBody& chaser_;
  int first_link_, n_joints_;

  State state_ = State::released;
  long command_step_ = -1, engaged_step_ = -1;
  // Bullet hands a multibody constraint to the solver only through the island of one of its body's colliders
  // (btMultiBodyJointMotor::getIslandIdA: the base's collider, else any link's; -1 without one, and then only one of
  // the motors was solved, measured). The braked links get colliders with an empty collision mask, as the gripper's.
  std::unique_ptr<btSphereShape> collider_shape_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;
};

}  // namespace ccsim::plant
