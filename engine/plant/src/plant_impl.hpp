#pragma once
// The plant's private parts: Plant::Impl (the Bullet worlds, the multibodies, the contact geometry, the panel, the
// drives) and the helpers its files share. plant.cpp: construction and the public calls; plant_build.cpp: the
// chaser and the target; panel.cpp: the solar panel; contact.cpp: the EE tip and the contact; step.cpp: one step;
// readout.cpp: the state read out of Bullet, the mass matrix.
#include "ccsim/plant/plant.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <LinearMath/btQuickprof.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
// The deformable solver's Krylov templates trip GCC's -Wmaybe-uninitialized through btAlignedObjectArray.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include "panel_truss.hpp"
#include "undamped_spring_force.hpp"
#pragma GCC diagnostic pop
#include "actuators.hpp"
#include "brakes.hpp"
#include "configure_for_space.hpp"
#include "direct_step.hpp"
#include "deepest_point.hpp"
#include "gripper.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

static_assert(sizeof(btScalar) == 8, "ccsim needs Bullet in double precision (pkg-config bullet-float64)");

namespace ccsim::plant {
namespace detail {

inline const btVector3 kZ(0, 0, 1);

// Bullet stores the base's world-to-base rotation; a planar angle is about +z.
inline btQuaternion worldToBody(double angle_rad) { return btQuaternion(kZ, btScalar(-angle_rad)); }
inline double planarAngle(const btQuaternion& world_to_body) {
  const btQuaternion q = world_to_body.inverse();  // body-to-world
  return 2.0 * std::atan2(q.z(), q.w());
}
inline double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// Bullet needs a positive link mass; a massless wheel or the slosh x carriage gets this much, taken
// from the base so the chaser's total mass (and its mass matrix) stays exact.
inline constexpr double kPlaceholderMass_kg = 1e-9;
// Truss verticals and diagonals are this much stiffer than the chords, so shear barely adds to bending
// (shared/bullet-facts.md: ~100x measured to work).
inline constexpr double kWebStiffnessFactor = 100;

// Bullet's default pools hold 4096 manifolds and 4096 collision algorithms, built and touched at construction
// (~2000 page faults, ~30 ms of a 0.4 s rigid run, measured). This plant makes one contact query at a time; the
// pools fall back to the heap if ever exhausted.
inline btDefaultCollisionConstructionInfo smallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 16;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
  return info;
}

}  // namespace detail

using namespace detail;

struct Plant::Impl {
  const Description desc;  // what was built (the plant keeps its own copy)
  // Without a panel the multibodies are stepped directly with Bullet's Featherstone routines (the same calls, in
  // the same order, as btMultiBodyDynamicsWorld::stepSimulation makes for them; bit-identical, tested) instead of
  // through the world, whose collision, island and constraint passes have nothing to do in this plant.
  bool step_directly = false;
  // With a panel, a deformable multibody world, so the panel (a btSoftBody) can be anchored to the base and
  // coupled both ways; without one, Bullet's plain multibody world, which holds the multibodies and answers the
  // contact query; it steps them only with PlantOptions::step_through_world (docs/plant.md, docs/benchmarks.md).
  btSoftBodyRigidBodyCollisionConfiguration collision_config{smallPools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btDeformableBodySolver deformable_solver;
  btDeformableMultiBodyConstraintSolver deformable_constraint_solver;
  btMultiBodyConstraintSolver rigid_solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  btDeformableMultiBodyDynamicsWorld* deformable = nullptr;  // == world when the panel is on
  std::unique_ptr<btMultiBody> chaser;
  std::unique_ptr<btMultiBody> target;
  // Panel: the truss soft body, its forces, and the base collider its root nodes are anchored to.
  std::unique_ptr<btBoxShape> base_shape;
  std::unique_ptr<btMultiBodyLinkCollider> base_collider;
  std::unique_ptr<btSoftBody> panel;
  std::unique_ptr<UndampedMassSpringForce> panel_springs;
  std::unique_ptr<btDeformableGravityForce> panel_gravity;
  // Slosh: chaser links slosh_x (prismatic along base x) and slosh_x + 1 (along y, carrying m_s).
  bool slosh_on = false;
  int slosh_x = -1;
  // Contact geometry: a sphere at the EE tip and the target's box, queried on the current state with
  // Bullet's narrow phase; they are not in the world, so the solver never makes contacts of its own.
  static constexpr double kTipRadius_m = 0.01;
  btSphereShape tip_shape{btScalar(kTipRadius_m)};
  std::unique_ptr<btBoxShape> target_shape;
  btCollisionObject tip_object, target_object;
  btVector3 contact_force_on_ee{0, 0, 0}, contact_point_W{0, 0, 0};
  double contact_force_N = 0;
  btVector3 target_half_extents_m{0, 0, 0};  // the target box as Bullet was given it (margin included)
  bool in_contact = false;
  int n_wheels = 0;
  int n_joints = 0;
  long steps = 0;
  ports::ActuatorCommand command;
  // Scratch buffers reused every step (no allocation in the loop).
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mutable std::vector<btVector3> omega_local, vel_local;
  mutable bool velocities_fresh = false;  // omega_local, vel_local are this step's (computed on first use)
  detail::DirectStep direct_step;
  // The gripper (desc.gripper; null without one). Declared after the world and the multibodies, so it is
  // destroyed before them (it removes its constraint and colliders from the world).
  std::unique_ptr<Gripper> gripper;
  // The drives (torque and wheel-speed limits) and the joint brakes (desc.brakes; null without them), declared
  // after the gripper: the brakes go first (they remove their motors and the collider they may have added).
  Actuators actuators{desc};
  std::unique_ptr<JointBrakes> brakes;

  // plant.cpp: the worlds and the bodies, built; removed from the world in reverse.
  Impl(const Description& d, const PlantOptions& options);
  ~Impl();
  // plant_build.cpp
  void buildChaser();
  void buildTarget();
  void checkDirectSteppingApplies() const;
  // panel.cpp
  void buildPanel();
  void keepPanelInPlane();
  void readPanel(PlantState& s, const btVector3& pb, double base_angle_rad) const;
  // contact.cpp: the EE (the last link's axis in W, its tip, its pose) and the contact force on it.
  btVector3 eeAxis() const;
  btVector3 eePoint() const;
  Pose2 eePose() const;
  void computeContact();
  void kinematicsAndContact();
  // step.cpp
  void applyCommand();
  void stepMultiBodies(btScalar dt);
  void updateGripper();
  void checkFinite() const;
  // readout.cpp
  static void addMomentum(PlantState& s, double m, double inertia, const btVector3& r, const btVector3& v, double w);
  void linkVelocities() const;
  void readState(PlantState& s) const;
  std::vector<double> massMatrix();
};

}  // namespace ccsim::plant
