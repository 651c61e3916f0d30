#pragma once
// The contact query's result of both plants (planar and spatial): the deepest penetrating point of the EE tip against
// the target. Internal to engine/plant.
#include <btBulletDynamicsCommon.h>

namespace ccsim::plant {

// Collects the deepest penetrating point of a contact query (distance < 0 only: the query also
// reports separated points within its threshold).
struct DeepestPoint : btCollisionWorld::ContactResultCallback {
  bool found = false;
  btVector3 on_a, on_b, normal_on_b;
  btScalar distance = 0;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    const btScalar d = cp.getDistance();
    if (d >= 0 || (found && d >= distance)) return 0;
    // The callback may see the pair in either order: report everything with the EE as A.
    const bool swapped = a->getCollisionObject() != ee_object;
    found = true;
    distance = d;
    on_a = swapped ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA();
    on_b = swapped ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
    normal_on_b = swapped ? -cp.m_normalWorldOnB : cp.m_normalWorldOnB;
    return 0;
  }
  const btCollisionObject* ee_object = nullptr;
};

}  // namespace ccsim::plant
