#include "brakes.hpp"

#include <algorithm>
#include <cmath>

namespace ccsim::plant {
namespace {

// The collider only carries an island tag (see brakes.hpp); its shape only gives the broadphase an AABB.
constexpr double kColliderRadius_m = 0.01;

}  // namespace

JointBrakes::JointBrakes(const BrakesDescription& cfg, double step_s, btMultiBodyDynamicsWorld& world,
                         btMultiBody& chaser, int first_link, int n_joints)
    : cfg_(cfg),
      step_s_(step_s),
      engage_steps_(std::max(1L, std::lround(cfg.engage_time_s / step_s))),
      world_(world),
      chaser_(chaser),
      first_link_(first_link),
      n_joints_(n_joints) {}

JointBrakes::~JointBrakes() {
  for (auto& m : motors_) world_.removeMultiBodyConstraint(m.get());
  for (auto& c : colliders_) {
    world_.removeCollisionObject(c.get());
    auto& link = chaser_.getLink(c->m_link);
    if (link.m_collider == c.get()) link.m_collider = nullptr;
  }
}

bool JointBrakes::command(bool engage, long step) {
  if (!engage || state_ != State::released) return false;
  state_ = State::engaging;
  command_step_ = step;
  return true;
}

bool JointBrakes::afterStep(long step) {
  if (state_ != State::engaging || step - command_step_ < engage_steps_) return false;
  engage();
  state_ = State::engaged;
  engaged_step_ = step;
  return true;
}

void JointBrakes::engage() {
  // Each braked link gets a collider unless it has one (the gripper's on the last link).
  collider_shape_ = std::make_unique<btSphereShape>(btScalar(kColliderRadius_m));
  for (int j = 0; j < n_joints_; ++j) {
    const int link = first_link_ + j;
    if (chaser_.getLink(link).m_collider != nullptr) continue;
    auto c = std::make_unique<btMultiBodyLinkCollider>(&chaser_, link);
    c->setCollisionShape(collider_shape_.get());
    c->setWorldTransform(chaser_.getLink(link).m_cachedWorldTransform);
    chaser_.getLink(link).m_collider = c.get();
    world_.addCollisionObject(c.get(), btBroadphaseProxy::StaticFilter, 0);  // mask 0: never a broadphase pair
    c->setActivationState(DISABLE_DEACTIVATION);
    colliders_.push_back(std::move(c));
  }
  // A velocity row per joint, target rate 0, its impulse within +-holding torque * dt: the joint stops if the brake
  // can stop it within the step and is held while the load stays below the holding torque; above it, it slips with
  // the holding torque opposing.
  const btScalar max_impulse = btScalar(cfg_.holding_torque_Nm * step_s_);
  for (int j = 0; j < n_joints_; ++j) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(&chaser_, first_link_ + j, btScalar(0), max_impulse);
    world_.addMultiBodyConstraint(motor.get());
    motors_.push_back(std::move(motor));
  }
}

void JointBrakes::read(PlantState& s) const {
  s.brake_state = static_cast<int>(state_);
  s.brake_engaged_time_s = engagedTime_s();
}

}  // namespace ccsim::plant
