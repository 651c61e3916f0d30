// The panel's spring force (engine/plant/src/undamped_spring_force.hpp) against Bullet's own
// btDeformableMassSpringForce with zero damping: the same truss, stepped implicitly in two identical worlds,
// must give the same node positions and velocities bit for bit (the optimisation skips exact zeros and reuses
// per-step geometry; it must not change a single rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>

#include "panel_truss.hpp"
#include "undamped_spring_force.hpp"
#pragma GCC diagnostic pop

namespace {

// A two-chord truss of `bays` bays (chords 0.025 m apart, 0.075 m bays), root pair pinned (zero inverse
// mass), stepped at 1e-4 s from an initial transverse velocity growing along the span.
struct TrussWorld {
  btSoftBodyRigidBodyCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btDeformableBodySolver body_solver;
  btDeformableMultiBodyConstraintSolver solver;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world;
  std::unique_ptr<btSoftBody> body;
  std::unique_ptr<btDeformableLagrangianForce> springs;
  btDeformableGravityForce gravity{btVector3(0, 0, 0)};
  ccsim::plant::UndampedMassSpringForce* ours = nullptr;

  // Bullet's own force, or ccsim's with the same two stiffnesses link by link (from the links' bending flags).
  enum class Force { bullets, ours };
  explicit TrussWorld(Force force) {
    solver.setDeformableSolver(&body_solver);
    world = std::make_unique<btDeformableMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &config, &body_solver);
    world->setGravity(btVector3(0, 0, 0));
    world->getWorldInfo().m_gravity.setValue(0, 0, 0);
    constexpr int kBays = 10;
    std::vector<btVector3> x;
    std::vector<btScalar> m;
    for (int i = 0; i <= kBays; ++i) {
      for (const double side : {0.5, -0.5}) {
        x.emplace_back(btScalar(0.075 * i), btScalar(0.025 * side), 0);
        m.push_back(i == 0 ? btScalar(0) : btScalar(0.06));
      }
    }
    body = std::make_unique<btSoftBody>(&world->getWorldInfo(), static_cast<int>(x.size()), x.data(), m.data());
    ccsim::plant::appendTrussLinks(*body, kBays);
    ccsim::plant::fixTrussRestState(*body);
    world->addSoftBody(body.get(), btBroadphaseProxy::DefaultFilter, 0);
    body->setActivationState(DISABLE_DEACTIVATION);
    for (int k = 0; k < body->m_nodes.size(); ++k) {
      const double xi = (k / 2) / 10.0;
      body->m_nodes[k].m_v = btVector3(0, btScalar(0.05 * xi * xi), 0);
      body->m_nodes[k].m_vn = body->m_nodes[k].m_v;
    }
    constexpr double kChord = 128.0, kWeb = 12800.0;  // N/m: the paper panel's truss (docs/plant.md)
    if (force == Force::ours) {
      auto f = std::make_unique<ccsim::plant::UndampedMassSpringForce>(
          ccsim::plant::UndampedMassSpringForce::byBendingFlag(*body, btScalar(kChord), btScalar(kWeb)));
      ours = f.get();
      springs = std::move(f);
    } else {
      springs = std::make_unique<btDeformableMassSpringForce>(btScalar(kChord), btScalar(0), true, btScalar(kWeb));
    }
    world->addForce(body.get(), springs.get());
    world->addForce(body.get(), &gravity);
    world->setImplicit(true);
    world->setLineSearch(false);
    world->setUseProjection(true);
    body_solver.setImplicit(true);
    body_solver.m_useProjection = true;
  }
  ~TrussWorld() {
    world->removeSoftBodyForce(body.get());
    world->removeSoftBody(body.get());
  }
  void step() { world->stepSimulation(btScalar(1e-4), 0, btScalar(1e-4)); }
};

// The two forces stepped side by side for 3000 steps: every node's position and velocity the same bits.
TEST(SpringForce, UndampedForceStepsBitIdenticalToBulletsOwn) {
  using F = TrussWorld::Force;
  TrussWorld bullet(F::bullets), ccsim(F::ours);
  double max_travel_m = 0;
  for (int n = 0; n < 3000; ++n) {
    bullet.step();
    ccsim.step();
    for (int k = 0; k < bullet.body->m_nodes.size(); ++k) {
      const auto& a = bullet.body->m_nodes[k];
      const auto& b = ccsim.body->m_nodes[k];
      ASSERT_EQ(std::memcmp(&a.m_x, &b.m_x, sizeof(btVector3)), 0) << "node " << k << " position at step " << n;
      ASSERT_EQ(std::memcmp(&a.m_v, &b.m_v, sizeof(btVector3)), 0) << "node " << k << " velocity at step " << n;
      max_travel_m = std::max(max_travel_m, std::fabs(static_cast<double>(a.m_x.y()) - (k % 2 == 0 ? 0.0125 : -0.0125)));
    }
  }
  // The truss really moved (the comparison is not between two resting bodies).
  EXPECT_GT(max_travel_m, 1e-5);
}

}  // namespace
