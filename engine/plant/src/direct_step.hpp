#pragma once
// One step of a multibody as btMultiBodyDynamicsWorld::stepSimulation does it when the world has nothing else to do
// for it (no colliders or constraints, no gravity, no sleeping, explicit Euler on a dynamic base): the articulated-body
// algorithm with the applied forces, which also integrates the velocities; the (zero) constraint velocity deltas; the
// positions; then the forces cleared. Bit for bit the world's step (tests/plant: planar and spatial), without its
// collision and solver passes. For both plants; internal to engine/plant.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <initializer_list>

namespace ccsim::plant::detail {

class DirectStep {
 public:
  void operator()(btMultiBody& mb, btScalar dt) {
    const int n = mb.getNumLinks() + 1;
    r_.resize(n);
    v_.resize(n);
    m_.resize(n);
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, r_, v_, m_, false, false, false);
    mb.processDeltaVeeMultiDof2();
    mb.stepPositionsMultiDof(dt);
    mb.clearForcesAndTorques();
  }

 private:
  btAlignedObjectArray<btScalar> r_;
  btAlignedObjectArray<btVector3> v_;
  btAlignedObjectArray<btMatrix3x3> m_;
};

// Whether the direct step equals the world's for these multibodies (null entries skipped) in this world.
inline bool directSteppingApplies(const btMultiBodyDynamicsWorld& world, std::initializer_list<const btMultiBody*> bodies) {
  const btVector3 g = world.getGravity();
  bool ok = world.getNumCollisionObjects() == 0 && world.getNumConstraints() == 0 &&
            world.getNumMultiBodyConstraints() == 0 && g.x() == 0 && g.y() == 0 && g.z() == 0;
  for (const btMultiBody* mb : bodies) {
    if (mb == nullptr) continue;
    ok = ok && mb->getBaseCollider() == nullptr && !mb->isUsingRK4Integration() && !mb->isBaseKinematic() &&
         !mb->getCanSleep() && !mb->internalNeedsJointFeedback();
    for (int i = 0; i < mb->getNumLinks(); ++i) ok = ok && mb->getLink(i).m_collider == nullptr;
  }
  return ok;
}

}  // namespace ccsim::plant::detail
