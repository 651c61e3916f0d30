#pragma once
// The spatial plant's Bullet world: its multibody world, or, with the panel, the deformable multibody world that
// steps the panel's soft body with the multibodies and couples them through its anchors (implicit, with projection,
// as the planar plant's panel: shared/bullet-facts.md). Internal to engine/plant.
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
// The deformable solver's Krylov templates trip GCC's -Wmaybe-uninitialized through btAlignedObjectArray.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#pragma GCC diagnostic pop

#include <memory>

#include "deformable_setup.hpp"

namespace ccsim::plant::detail {

struct SpatialWorld {
  explicit SpatialWorld(bool with_soft_bodies) {
    if (with_soft_bodies) {
      collision = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>();
      dispatcher = std::make_unique<btCollisionDispatcher>(collision.get());
      deformable_solver = std::make_unique<btDeformableBodySolver>();
      auto constraints = std::make_unique<btDeformableMultiBodyConstraintSolver>();
      constraints->setDeformableSolver(deformable_solver.get());
      auto w = std::make_unique<btDeformableMultiBodyDynamicsWorld>(dispatcher.get(), &broadphase, constraints.get(),
                                                                   collision.get(), deformable_solver.get());
      w->getWorldInfo().m_gravity.setValue(0, 0, 0);
      useImplicitProjection(*w, *deformable_solver);
      deformable = w.get();
      solver = std::move(constraints);
      world = std::move(w);
    } else {
      collision = std::make_unique<btDefaultCollisionConfiguration>();
      dispatcher = std::make_unique<btCollisionDispatcher>(collision.get());
      solver = std::make_unique<btMultiBodyConstraintSolver>();
      world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), &broadphase, solver.get(), collision.get());
    }
    world->setGravity(btVector3(0, 0, 0));
  }
  ~SpatialWorld() {
    world.reset();  // before what it was built on
  }
  SpatialWorld(const SpatialWorld&) = delete;
  SpatialWorld& operator=(const SpatialWorld&) = delete;

  std::unique_ptr<btCollisionConfiguration> collision;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  btDbvtBroadphase broadphase;
  std::unique_ptr<btDeformableBodySolver> deformable_solver;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  btDeformableMultiBodyDynamicsWorld* deformable = nullptr;  // == world.get() with soft bodies
};

}  // namespace ccsim::plant::detail
