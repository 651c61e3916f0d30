#include "gripper.hpp"

#include <algorithm>
#include <cmath>

namespace ccsim::plant {
namespace {

// The colliders only carry island tags (see gripper.hpp); their shape only gives the broadphase an AABB.
constexpr double kColliderRadius_m = 0.01;

}  // namespace

Gripper::Gripper(const GripperDescription& cfg, const btVector3& fixture_point_T, const btVector3& fixture_normal_T,
                 double step_s, btMultiBodyDynamicsWorld& world, btMultiBody& chaser, int link, btMultiBody& target)
    : cfg_(cfg),
      contact_point_T_(fixture_point_T),
      contact_normal_T_(fixture_normal_T),
      step_s_(step_s),
      closing_steps_(std::max(1L, std::lround(cfg.closing_time_s / step_s))),
      world_(world),
      chaser_(chaser),
      link_(link),
      target_(target) {
  for (auto& a : row_axis_) a.setValue(0, 0, 0);
}

Gripper::~Gripper() {
  if (constraint_) world_.removeMultiBodyConstraint(constraint_.get());
  if (link_collider_) {
    world_.removeCollisionObject(link_collider_.get());
    chaser_.getLink(link_).m_collider = nullptr;
  }
  if (target_collider_) {
    world_.removeCollisionObject(target_collider_.get());
    target_.setBaseCollider(nullptr);
  }
}

bool Gripper::command(bool close, long step) {
  if (!close || state_ != State::open) return false;
  state_ = State::closing;
  close_step_ = step;
  closure_ = 0;
  return true;
}

void Gripper::beforeStep() {
  if (state_ != State::holding) return;
  // btMultiBodyFixedConstraint::createConstraintRows: rows 0-2 are the world x, y, z directions at the pivots,
  // rows 3-5 the columns of the link's frame localFrameToWorld(link, frameInA), all built on the pose before the
  // step (the solve precedes the position update).
  const btMatrix3x3 frame_W = chaser_.localFrameToWorld(link_, constraint_->getFrameInA());
  for (int k = 0; k < 3; ++k) row_axis_[k] = frame_W.getColumn(k);
  pivot_from_target_com_ = target_.localPosToWorld(-1, constraint_->getPivotInB()) - target_.getBasePos();
}

bool Gripper::afterStep(long step, const btVector3& tip_W, const btVector3& axis_W,
                        const btQuaternion& link_world_to_local, const btVector3& link_origin_W) {
  if (state_ == State::holding) {
    // Bullet's sign convention (btMultiBodyConstraint::fillMultiBodyConstraint): a row's impulse λ acts with +J on
    // body A and with -J on body B, the target; the generalized impulse on the target's base is -λ along the row's
    // direction at pivot B (linear rows) or -λ about its axis (angular rows). Divided by dt: the mean force and
    // moment of the step.
    const btScalar inv_dt = btScalar(1.0 / step_s_);
    force_on_target_.setValue(0, 0, 0);
    torque_on_target_.setValue(0, 0, 0);
    for (int i = 0; i < 3; ++i) {
      btVector3 e(0, 0, 0);
      e[i] = 1;
      const btVector3 f = -constraint_->getAppliedImpulse(i) * inv_dt * e;
      force_on_target_ += f;
      torque_on_target_ += pivot_from_target_com_.cross(f);
      torque_on_target_ += -constraint_->getAppliedImpulse(3 + i) * inv_dt * row_axis_[i];
    }
    return false;
  }
  if (state_ != State::closing) return false;
  const long elapsed = step - close_step_;
  closure_ = std::min(1.0, static_cast<double>(elapsed) / static_cast<double>(closing_steps_));
  if (elapsed < closing_steps_) return false;
  closure_ = 1;
  // The capture envelope at closure: the tip within capture_radius_m of the target's contact point, the EE axis
  // within capture_angle_rad of the contact normal (into the target), both in W on the target's current pose.
  const btQuaternion target_to_world = target_.getWorldToBaseRot().inverse();
  const btVector3 contact_W = target_.getBasePos() + quatRotate(target_to_world, contact_point_T_);
  const btVector3 normal_W = quatRotate(target_to_world, contact_normal_T_);
  const double distance = (tip_W - contact_W).length();
  const double angle = std::acos(std::clamp(static_cast<double>(axis_W.dot(normal_W)), -1.0, 1.0));
  if (!(distance <= cfg_.capture_radius_m && angle <= cfg_.capture_angle_rad)) {
    state_ = State::missed;
    return false;
  }
  attach(tip_W, link_world_to_local, link_origin_W);
  state_ = State::holding;
  grasp_step_ = step;
  return true;
}

void Gripper::attach(const btVector3& tip_W, const btQuaternion& link_world_to_local, const btVector3& link_origin_W) {
  collider_shape_ = std::make_unique<btSphereShape>(btScalar(kColliderRadius_m));
  const btQuaternion target_world_to_base = target_.getWorldToBaseRot();
  link_collider_ = std::make_unique<btMultiBodyLinkCollider>(&chaser_, link_);
  link_collider_->setCollisionShape(collider_shape_.get());
  link_collider_->setWorldTransform(btTransform(link_world_to_local.inverse(), link_origin_W));
  chaser_.getLink(link_).m_collider = link_collider_.get();
  target_collider_ = std::make_unique<btMultiBodyLinkCollider>(&target_, -1);
  target_collider_->setCollisionShape(collider_shape_.get());
  target_collider_->setWorldTransform(btTransform(target_world_to_base.inverse(), target_.getBasePos()));
  target_.setBaseCollider(target_collider_.get());
  for (btMultiBodyLinkCollider* c : {link_collider_.get(), target_collider_.get()}) {
    world_.addCollisionObject(c, btBroadphaseProxy::StaticFilter, 0);  // mask 0: never a broadphase pair
    c->setActivationState(DISABLE_DEACTIVATION);
  }
  // Pivot at the EE tip, frames from the current relative orientation: zero position and angle error at creation,
  // so nothing snaps. frameInB = identity (the target's axes); frameInA maps them into the link frame, so that
  // localFrameToWorld(link, frameInA) equals the target's rotation now.
  const btVector3 pivot_in_link = quatRotate(link_world_to_local, tip_W - link_origin_W);
  const btVector3 pivot_in_target = quatRotate(target_world_to_base, tip_W - target_.getBasePos());
  const btMatrix3x3 frame_in_link = btMatrix3x3(link_world_to_local) * btMatrix3x3(target_world_to_base.inverse());
  constraint_ = std::make_unique<btMultiBodyFixedConstraint>(&chaser_, link_, &target_, -1, pivot_in_link,
                                                             pivot_in_target, frame_in_link,
                                                             btMatrix3x3::getIdentity());
  // Bullet clamps each row's impulse to +-100 N s per step by default; the grasp is rigid, not a breakaway joint.
  constraint_->setMaxAppliedImpulse(btScalar(BT_LARGE_FLOAT));
  world_.addMultiBodyConstraint(constraint_.get());
  // Bullet's solver starts every row from zero impulse and stops after m_numIterations (10) Gauss-Seidel sweeps; the
  // rows' residual leaves the pivots apart by a few nm, and the linear rows' equal and opposite forces at points that
  // far apart are a moment: angular momentum drifted 4.2e-7 N m s in 5 s (measured; docs/plant.md). Warm starting
  // the rows from the last step's impulses (this flag concerns only multibody constraints and multibody contact
  // manifolds, of which this plant has none) brings that to 4.9e-9 at no measurable cost per step.
  world_.getSolverInfo().m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  world_.getSolverInfo().m_articulatedWarmstartingFactor = 1;
}

void Gripper::read(PlantState& s) const {
  s.gripper_state = static_cast<int>(state_);
  s.gripper_closure = closure_;
  s.grasp_time_s = graspTime_s();
  s.grasp_force_W_N = {force_on_target_.x(), force_on_target_.y()};
  s.grasp_torque_Nm = torque_on_target_.z();
}

}  // namespace ccsim::plant
