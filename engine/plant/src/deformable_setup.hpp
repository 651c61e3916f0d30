#pragma once
// What both plants' panels need of Bullet's deformable world (shared/bullet-facts.md, "Flexible panel as a soft
// body"): the implicit step with projection and no line search, and a collider on the base that carries the panel's
// anchors without ever making a contact. Internal to engine/plant.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
// The deformable solver's Krylov templates trip GCC's -Wmaybe-uninitialized through btAlignedObjectArray.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#pragma GCC diagnostic pop

#include <memory>

namespace ccsim::plant::detail {

// Implicit (backward Euler), with the anchored nodes projected out of the solve, no line search (explicit mode fails
// silently when the step is too large).
inline void useImplicitProjection(btDeformableMultiBodyDynamicsWorld& world, btDeformableBodySolver& solver) {
  world.setImplicit(true);
  world.setLineSearch(false);
  world.setUseProjection(true);
  solver.setImplicit(true);
  solver.m_useProjection = true;
}

// The base's collider, in the world with an empty collision mask (it never makes contacts) and at the base's pose
// now: the anchors follow it.
inline std::unique_ptr<btMultiBodyLinkCollider> attachBaseCollider(btMultiBodyDynamicsWorld& world, btMultiBody& chaser,
                                                                   btCollisionShape& shape) {
  auto collider = std::make_unique<btMultiBodyLinkCollider>(&chaser, -1);
  collider->setCollisionShape(&shape);
  collider->setWorldTransform(btTransform(chaser.getWorldToBaseRot().inverse(), chaser.getBasePos()));
  chaser.setBaseCollider(collider.get());
  world.addCollisionObject(collider.get(), btBroadphaseProxy::StaticFilter, 0);
  return collider;
}

// The static tip-load deflection shape of a cantilever, ξ²(3 − ξ)/2 at ξ = s/L (1 at the tip): both panels' initial
// excitation.
inline double tipLoadShape(double xi) { return 0.5 * xi * xi * (3.0 - xi); }

}  // namespace ccsim::plant::detail
