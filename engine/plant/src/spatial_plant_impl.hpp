#pragma once
// The spatial plant's private parts (spatial.hpp; docs/plant.md, "The spatial plant"): SpatialPlant::Impl (the Bullet
// world, the multibodies, the contact geometry, the drives, the gripper, the panel) and the helpers its files share.
// spatial_plant.cpp: construction and the public calls; spatial_contact.cpp: the EE, the contact and the gripper;
// spatial_readout.cpp: the state read out of Bullet; spatial_world.hpp: the world; spatial_panel.cpp: the panel.
//
// The spatial plant (spatial.hpp; docs/plant.md, "The spatial plant"). Bullet's multibody takes a diagonal inertia
// in each body's frame and puts that frame at the body's CoM: every body is built in its principal frame C (at its
// CoM, axes the eigenvectors of its tensor), and the description's frames (B, the link frames L_i at their joints)
// are recovered from it when the state is read. With Q the principal rotation of a body (columns: its principal axes
// in its own frame), link i's Bullet frame at q = 0 is R_{C(i-1) C(i)} = Q(i-1)^T J_i Q(i) (J_i the joint rotation),
// its joint axis Q(i)^T a_i, the pivot Q(i-1)^T (p_i − c(i-1)) from the parent's CoM and Q(i)^T c_i to its own CoM.
// Bullet turns a revolute link by R(axis, q) on the right of its q = 0 rotation, as the model does.
#include "ccsim/plant/spatial.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "actuators.hpp"
#include "brakes.hpp"
#include "direct_step.hpp"
#include "gripper.hpp"
#include "spatial_conversions.hpp"
#include "spatial_panel.hpp"
#include "spatial_world.hpp"

namespace ccsim::plant {
namespace spatial {

// Bullet needs a positive link mass: a massless wheel gets this much, taken from the base (as the planar plant's);
// and positive moments: a wheel without a transverse inertia (the scenario's default 0) gets this much.
inline constexpr double kPlaceholderMass_kg = 1e-9;
inline constexpr double kPlaceholderInertia_kgm2 = 1e-9;
// The world solver's Gauss-Seidel sweeps once the joint brakes hold (spatial_plant.cpp).
inline constexpr int kBrakeSolverIterations = 50;

inline double transverse(const SpatialWheelDescription& w) {
  return w.transverse_inertia_kgm2 > 0 ? w.transverse_inertia_kgm2 : kPlaceholderInertia_kgm2;
}

// A body's principal frame: its principal moments and the rotation Q (columns: the principal axes, a proper
// rotation) with I = Q diag(moments) Q^T.
struct Principal {
  Eigen::Vector3d moments;
  Eigen::Matrix3d Q;
};

// A description's rotation must be one (orthonormal, det +1) and an axis must have a direction.
inline void checkRotation(const Eigen::Matrix3d& R, const std::string& what) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      std::fabs(R.determinant() - 1) > 1e-9)
    throw std::invalid_argument("spatial plant: " + what + " is not a rotation");
}
inline void checkAxis(const Eigen::Vector3d& a, const std::string& what) {
  if (!a.allFinite() || !(a.norm() > 1e-12)) throw std::invalid_argument("spatial plant: " + what + " has no direction");
}

inline Principal principal(const Eigen::Matrix3d& I, const std::string& what) {
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * std::max(1.0, I.norm()))
    throw std::invalid_argument("spatial plant: " + what + "'s inertia tensor is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Principal p{es.eigenvalues(), es.eigenvectors()};
  if (!(p.moments.minCoeff() > 0)) throw std::invalid_argument("spatial plant: " + what + "'s inertia is not positive definite");
  if (p.Q.determinant() < 0) p.Q.col(2) = -p.Q.col(2);
  return p;
}

// The same rotation of every body, frozen for the readout: Q (principal in own frame) and the CoM in the own frame.
struct BodyFrame {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double mass = 0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM, own frame
};

}  // namespace spatial

struct SpatialPlant::Impl {
  SpatialDescription d;
  // The world: Bullet's multibody world, or with the panel its deformable multibody world (spatial_world.hpp).
  detail::SpatialWorld parts{d.panel.has_value()};
  btMultiBodyDynamicsWorld& world = *parts.world;
  std::unique_ptr<btMultiBody> mb;
  std::unique_ptr<btMultiBody> target;  // a free body, no links (null without a target)
  spatial::BodyFrame base, target_frame;
  std::vector<spatial::BodyFrame> wheels, links;  // wheels: Q maps the wheel frame (z along the axis) into B
  int nw = 0, nj = 0;
  long steps = 0;
  ports::ActuatorCommand command;        // the torques held since setTorques, as the drives take them
  std::unique_ptr<Actuators> drives;     // the planar plant's drives (actuators.hpp), on this multibody's layout
  // The contact: the tip sphere and the target's box, queried on the state with Bullet's narrow phase (not in the
  // world: the solver makes no contacts of its own); the force found after a step acts over the next.
  btSphereShape tip_shape{btScalar(kSpatialTipRadius_m)};
  std::unique_ptr<btBoxShape> box_shape;
  btCollisionObject tip_object, box_object;
  btVector3 force_on_ee{0, 0, 0}, contact_point{0, 0, 0}, contact_normal{0, 0, 0};
  bool in_contact = false;

  // Stepped by the direct multibody step (direct_step.hpp) until the gripper holds (the world's solver enforces the
  // grasp), or always through the world (PlantOptions::step_through_world: the reference for their equality; and with
  // the panel, which only the deformable world steps).
  bool step_directly = false;
  detail::DirectStep direct_step;
  // The panel (null without one), built after the chaser and the target, removed before them.
  std::unique_ptr<detail::SpatialPanel> panel;

  btAlignedObjectArray<btQuaternion> fk_q;  // world-to-link rotations and CoMs of the last contact query
  btAlignedObjectArray<btVector3> fk_o;
  std::vector<btVector3> omega, vel;  // the links' velocities, local frames, of the last contact
  // Declared last: destroyed first (they remove their constraints and colliders from the world; the brakes before
  // the gripper, whose collider on the last link they may share).
  std::unique_ptr<Gripper> gripper;
  std::unique_ptr<JointBrakes> brakes;

  // spatial_plant.cpp
  Impl(const SpatialDescription& desc, const PlantOptions& options);
  ~Impl();
  void build();
  void setInitialState();
  void buildTarget(const SpatialTargetDescription& t);
  void checkFinite() const;
  // spatial_readout.cpp
  void readDrivesGripperContact(SpatialPlantState& s) const;
  // spatial_contact.cpp
  // The last link's frame and the EE in W, from Bullet's state (the link's principal frame, turned back).
  struct Ee {
    Eigen::Matrix3d R_WL, R_WE;
    Eigen::Vector3d p_L, p_E, com;
  };
  Ee ee() const;
  // The contact force for the state after the last step: the tip sphere (its centre kSpatialTipRadius_m short of the
  // EE point along the EE's +z) against the target's box, the spring-damper on the depth and its rate at the deepest
  // point, never pulling.
  void computeContact();
  // Equal and opposite at the contact point, each with its moment about its body's CoM (W).
  void applyContact();
  void buildGripper();
  // After a step (with this step's kinematics from computeContact): the closure, the envelope test and the grasp.
  void updateGripper();
};

}  // namespace ccsim::plant
