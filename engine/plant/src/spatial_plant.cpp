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
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btQuickprof.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "ccsim/plant/plant.hpp"
#include "actuators.hpp"
#include "bullet_mass_matrix.hpp"
#include "configure_for_space.hpp"
#include "deepest_point.hpp"
#include "direct_step.hpp"
#include "divergence.hpp"
#include "gripper.hpp"

namespace ccsim::plant {
namespace {

// Bullet needs a positive link mass: a massless wheel gets this much, taken from the base (as the planar plant's);
// and positive moments: a wheel without a transverse inertia (the scenario's default 0) gets this much.
constexpr double kPlaceholderMass_kg = 1e-9;
constexpr double kPlaceholderInertia_kgm2 = 1e-9;

double transverse(const SpatialWheelDescription& w) {
  return w.transverse_inertia_kgm2 > 0 ? w.transverse_inertia_kgm2 : kPlaceholderInertia_kgm2;
}

Eigen::Vector3d v3(const Vec3& v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d m3(const Mat3& m) {
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}
btVector3 bt(const Eigen::Vector3d& v) { return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())}; }
btQuaternion btRotation(const Eigen::Matrix3d& R) {  // the rotation R as Bullet's quaternion
  const Eigen::Quaterniond q(R);
  return {btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())};
}
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d eig(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}
SpatialPose pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {{p.x(), p.y(), p.z()}, {q.w(), q.x(), q.y(), q.z()}};
}

// A body's principal frame: its principal moments and the rotation Q (columns: the principal axes, a proper
// rotation) with I = Q diag(moments) Q^T.
struct Principal {
  Eigen::Vector3d moments;
  Eigen::Matrix3d Q;
};

// A description's rotation must be one (orthonormal, det +1) and an axis must have a direction.
void checkRotation(const Eigen::Matrix3d& R, const std::string& what) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      std::fabs(R.determinant() - 1) > 1e-9)
    throw std::invalid_argument("spatial plant: " + what + " is not a rotation");
}
void checkAxis(const Eigen::Vector3d& a, const std::string& what) {
  if (!a.allFinite() || !(a.norm() > 1e-12)) throw std::invalid_argument("spatial plant: " + what + " has no direction");
}

Principal principal(const Eigen::Matrix3d& I, const std::string& what) {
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

}  // namespace

struct SpatialPlant::Impl {
  SpatialDescription d;
  btDefaultCollisionConfiguration collision;
  btCollisionDispatcher dispatcher{&collision};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision};
  std::unique_ptr<btMultiBody> mb;
  std::unique_ptr<btMultiBody> target;  // a free body, no links (null without a target)
  BodyFrame base, target_frame;
  std::vector<BodyFrame> wheels, links;  // wheels: Q maps the wheel frame (z along the axis) into B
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
  // grasp), or always through the world (PlantOptions::step_through_world: the reference for their equality).
  bool step_directly = false;
  detail::DirectStep direct_step;

  Impl(const SpatialDescription& desc, const PlantOptions& options) : d(desc) {
    btSetCustomEnterProfileZoneFunc([](const char*) {});
    btSetCustomLeaveProfileZoneFunc([] {});
    nw = static_cast<int>(d.wheels.size());
    nj = static_cast<int>(d.links.size());
    if (!(d.step_s > 0)) throw std::invalid_argument("spatial plant: step_s must be > 0");
    checkRotation(m3(d.ee_rotation_last), "the EE's rotation");
    if (nj < 1) throw std::invalid_argument("spatial plant: the arm needs a link at least");
    world.setGravity(btVector3(0, 0, 0));
    build();
    setInitialState();
    world.addMultiBody(mb.get());
    if (d.target) buildTarget(*d.target);
    computeContact();
    buildGripper();
    step_directly = !options.step_through_world && detail::directSteppingApplies(world, {mb.get(), target.get()});
    command.wheel_torque_Nm.assign(static_cast<std::size_t>(nw), 0.0);
    command.joint_torque_Nm.assign(static_cast<std::size_t>(nj), 0.0);
    std::vector<double> joint_max, wheel_max, wheel_rate;
    for (const auto& l : d.links) joint_max.push_back(l.max_torque_Nm);
    for (const auto& w : d.wheels) {
      wheel_max.push_back(w.max_torque_Nm);
      wheel_rate.push_back(w.max_momentum_Nms / w.spin_inertia_kgm2);  // h = I_s ω (0: not limited)
    }
    drives = std::make_unique<Actuators>(d.drive_limits, joint_max, wheel_max, wheel_rate);
  }
  ~Impl() {
    if (target) world.removeMultiBody(target.get());
    if (mb) world.removeMultiBody(mb.get());
  }

  // The target on its principal axes, as every body of the chaser.
  void buildTarget(const SpatialTargetDescription& t) {
    if (!(t.inertia.mass_kg > 0)) throw std::invalid_argument("spatial plant: the target's mass must be > 0");
    if (v3(t.inertia.com_m).norm() != 0)
      throw std::invalid_argument("spatial plant: the target's frame must be at its CoM (com_m = 0)");
    const Principal p = principal(m3(t.inertia.inertia_kgm2), "the target");
    target_frame.Q = p.Q;
    target_frame.mass = t.inertia.mass_kg;
    target_frame.inertia = m3(t.inertia.inertia_kgm2);
    target = std::make_unique<btMultiBody>(0, btScalar(t.inertia.mass_kg), bt(p.moments), false, false);
    target->finalizeMultiDof();
    detail::configureForSpace(*target);
    const Eigen::Matrix3d R_WT =
        Eigen::Quaterniond(t.orientation[0], t.orientation[1], t.orientation[2], t.orientation[3]).normalized()
            .toRotationMatrix();
    target->setBasePos(bt(v3(t.position_m)));
    target->setWorldToBaseRot(btRotation((R_WT * p.Q).transpose()));
    target->setBaseVel(bt(v3(t.velocity_mps)));
    target->setBaseOmega(bt(v3(t.angular_velocity_W_radps)));
    world.addMultiBody(target.get());
    box_shape = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(0.5 * v3(t.size_m))));
    tip_object.setCollisionShape(&tip_shape);
    box_object.setCollisionShape(box_shape.get());
  }

  // The last link's frame and the EE in W, from Bullet's state (the link's principal frame, turned back).
  struct Ee {
    Eigen::Matrix3d R_WL, R_WE;
    Eigen::Vector3d p_L, p_E, com;
  };
  Ee ee() const {
    const int last = nw + nj - 1;
    Ee e;
    e.com = eig(fk_o[last + 1]);
    e.R_WL = eig(fk_q[last + 1]).transpose() * links.back().Q.transpose();
    e.p_L = e.com - e.R_WL * links.back().com;
    e.p_E = e.p_L + e.R_WL * v3(d.ee_position_last_m);
    e.R_WE = e.R_WL * m3(d.ee_rotation_last);
    return e;
  }

  // The contact force for the state after the last step: the tip sphere (its centre kSpatialTipRadius_m short of the
  // EE point along the EE's +z) against the target's box, the spring-damper on the depth and its rate at the deepest
  // point, never pulling.
  void computeContact() {
    in_contact = false;
    force_on_ee.setValue(0, 0, 0);
    if (!target) return;
    fk_q.resize(mb->getNumLinks() + 1);
    fk_o.resize(mb->getNumLinks() + 1);
    mb->forwardKinematics(fk_q, fk_o);
    const Ee e = ee();
    const Eigen::Vector3d z = e.R_WE.col(2);
    tip_object.setWorldTransform(btTransform(btQuaternion::getIdentity(), bt(Eigen::Vector3d(e.p_E - kSpatialTipRadius_m * z))));
    // The box is in the target's own axes T, not its principal frame: R_WT = R_WC Qᵀ.
    const Eigen::Matrix3d R_WT = eig(target->getWorldToBaseRot()).transpose() * target_frame.Q.transpose();
    box_object.setWorldTransform(btTransform(btRotation(R_WT), target->getBasePos()));
    DeepestPoint hit;
    hit.ee_object = &tip_object;
    world.contactPairTest(&tip_object, &box_object, hit);
    if (!hit.found) return;
    const Eigen::Vector3d n = eig(hit.normal_on_b);  // from the target towards the EE
    const Eigen::Vector3d p = 0.5 * (eig(hit.on_a) + eig(hit.on_b));
    // The contact point's velocity on the last link and on the target.
    const int last = nw + nj - 1;
    omega.resize(static_cast<std::size_t>(mb->getNumLinks() + 1));  // no allocation after the first contact
    vel.resize(omega.size());
    mb->compTreeLinkVelocities(omega.data(), vel.data());
    const Eigen::Matrix3d R_WC = eig(fk_q[last + 1]).transpose();
    const Eigen::Vector3d w_link = R_WC * eig(omega[static_cast<std::size_t>(last + 1)]);
    const Eigen::Vector3d v_link = R_WC * eig(vel[static_cast<std::size_t>(last + 1)]) + w_link.cross(p - e.com);
    const Eigen::Vector3d v_t = eig(target->getBaseVel()) + eig(target->getBaseOmega()).cross(p - eig(target->getBasePos()));
    const Eigen::Vector3d v_rel = v_link - v_t;  // the EE's contact point relative to the target's
    const double depth = -hit.distance, depth_rate = -v_rel.dot(n);
    const double f = std::max(0.0, d.contact.stiffness_Npm * depth + d.contact.damping_Nspm * depth_rate);
    if (!(f > 0)) return;
    in_contact = true;
    contact_normal = bt(n);
    // Coulomb friction against the EE's sliding on the face: μ f, along minus the tangential velocity (linear below
    // kStictionSpeed_mps).
    Eigen::Vector3d force = f * n;
    const Eigen::Vector3d slide = v_rel - v_rel.dot(n) * n;
    if (d.friction > 0 && slide.norm() > 0)
      force -= d.friction * f * std::min(1.0, slide.norm() / kStictionSpeed_mps) * slide.normalized();
    force_on_ee = bt(force);
    contact_point = bt(p);
  }

  // Equal and opposite at the contact point, each with its moment about its body's CoM (W).
  void applyContact() {
    if (!in_contact) return;
    const int last = nw + nj - 1;
    const btVector3 c_link = fk_o[last + 1];
    mb->addLinkForce(last, force_on_ee);
    mb->addLinkTorque(last, (contact_point - c_link).cross(force_on_ee));
    target->addBaseForce(-force_on_ee);
    target->addBaseTorque((contact_point - target->getBasePos()).cross(-force_on_ee));
  }

  btAlignedObjectArray<btQuaternion> fk_q;  // world-to-link rotations and CoMs of the last contact query
  btAlignedObjectArray<btVector3> fk_o;
  std::vector<btVector3> omega, vel;  // the links' velocities, local frames, of the last contact
  // Declared last: destroyed first (it removes its constraint and colliders from the world).
  std::unique_ptr<Gripper> gripper;

  void buildGripper() {
    if (!d.gripper) return;
    if (!target) throw std::invalid_argument("spatial plant: a gripper needs a target");
    const auto& t = *d.target;
    const Eigen::Vector3d n = v3(t.fixture_normal).normalized();
    gripper = std::make_unique<Gripper>(*d.gripper, bt(Eigen::Vector3d(target_frame.Q.transpose() * v3(t.fixture_point_m))),
                                        bt(Eigen::Vector3d(target_frame.Q.transpose() * n)), d.step_s, world, *mb,
                                        nw + nj - 1, *target);
  }

  // After a step (with this step's kinematics from computeContact): the closure, the envelope test and the grasp.
  void updateGripper() {
    if (!gripper) return;
    const Ee e = ee();
    const int last = nw + nj - 1;
    if (gripper->afterStep(steps, bt(e.p_E), bt(Eigen::Vector3d(e.R_WE.col(2))), fk_q[last + 1], fk_o[last + 1]))
      step_directly = false;
  }

  void build() {
    const Principal pb = principal(m3(d.base_inertia_kgm2), "the base");
    base.Q = pb.Q;
    base.mass = d.base_mass_kg;
    base.inertia = m3(d.base_inertia_kgm2);
    int placeholders = d.slosh ? 2 : 0;  // the slosh's two carriages
    for (const auto& w : d.wheels) placeholders += w.mass_kg > 0 ? 0 : 1;
    const double slosh_in_base = d.slosh && d.slosh->included_in_base_mass ? d.slosh->mass_kg : 0.0;
    const double base_mass = d.base_mass_kg - slosh_in_base - placeholders * kPlaceholderMass_kg;
    if (!(base_mass > 0)) throw std::invalid_argument("spatial plant: the base's mass must be > 0");
    if (d.slosh && !(d.slosh->mass_kg > 0)) throw std::invalid_argument("spatial plant: the slosh mass must be > 0");
    mb = std::make_unique<btMultiBody>(nw + nj + (d.slosh ? 3 : 0), btScalar(base_mass), bt(pb.moments), false, false);
    // Wheels: each in a frame W with z along its axis, at its CoM; a child of the base.
    for (int k = 0; k < nw; ++k) {
      const auto& w = d.wheels[static_cast<std::size_t>(k)];
      checkAxis(v3(w.axis_B), "wheel " + std::to_string(k + 1) + "'s axis");
      if (!(w.mass_kg >= 0)) throw std::invalid_argument("spatial plant: wheel " + std::to_string(k + 1) + "'s mass is negative");
      const Eigen::Vector3d a = v3(w.axis_B).normalized();
      BodyFrame f;
      f.Q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();  // W in B
      f.com = v3(w.position_B_m);
      f.mass = w.mass_kg;
      f.inertia = f.Q * Eigen::Vector3d(transverse(w), transverse(w), w.spin_inertia_kgm2).asDiagonal() * f.Q.transpose();
      if (!(w.spin_inertia_kgm2 > 0))
        throw std::invalid_argument("spatial plant: wheel " + std::to_string(k + 1) + "'s spin inertia must be > 0");
      const Eigen::Matrix3d R0 = base.Q.transpose() * f.Q;  // the wheel frame in the base's principal frame
      mb->setupRevolute(k, btScalar(w.mass_kg > 0 ? w.mass_kg : kPlaceholderMass_kg),
                        btVector3(btScalar(transverse(w)), btScalar(transverse(w)), btScalar(w.spin_inertia_kgm2)),
                        -1, btRotation(R0.transpose()), btVector3(0, 0, 1), bt(Eigen::Vector3d(base.Q.transpose() * f.com)),
                        btVector3(0, 0, 0), true);
      wheels.push_back(f);
    }
    // The arm: link i in its principal frame at its CoM.
    for (int i = 0; i < nj; ++i) {
      const auto& l = d.links[static_cast<std::size_t>(i)];
      checkAxis(v3(l.axis), "link " + std::to_string(i + 1) + "'s joint axis");
      checkRotation(m3(l.joint_rotation_parent), "link " + std::to_string(i + 1) + "'s joint rotation");
      const Principal pl = principal(m3(l.inertia.inertia_kgm2), "link " + std::to_string(i + 1));
      if (!(l.inertia.mass_kg > 0)) throw std::invalid_argument("spatial plant: link " + std::to_string(i + 1) + "'s mass must be > 0");
      BodyFrame f;
      f.Q = pl.Q;
      f.com = v3(l.inertia.com_m);
      f.mass = l.inertia.mass_kg;
      f.inertia = m3(l.inertia.inertia_kgm2);
      const BodyFrame& parent = i == 0 ? base : links.back();
      const Eigen::Matrix3d R0 = parent.Q.transpose() * m3(l.joint_rotation_parent) * f.Q;  // C(i) in C(i-1), q = 0
      const Eigen::Vector3d axis = f.Q.transpose() * v3(l.axis).normalized();
      const Eigen::Vector3d to_pivot = parent.Q.transpose() * (v3(l.joint_position_parent_m) - parent.com);
      mb->setupRevolute(nw + i, btScalar(f.mass), bt(pl.moments), i == 0 ? -1 : nw + i - 1,
                        btRotation(R0.transpose()), bt(axis), bt(to_pivot), bt(Eigen::Vector3d(f.Q.transpose() * f.com)), true);
      links.push_back(f);
    }
    // Slosh: three prismatic links at the base CoM after the arm (wheel and joint indices unchanged), along the base's
    // x, y and z (placeholder carriages on x and y, the point mass on z); the spring-damper is applied every step.
    if (d.slosh) {
      // The carriages' frames are B's (as the links': rotParentToThis = R0ᵀ with R0 = B in C = Qᵀ): each slides
      // along its own axis of B.
      const btQuaternion parent_to_B = btRotation(base.Q);
      for (int a = 0; a < 3; ++a) {
        const bool mass = a == 2;
        mb->setupPrismatic(nw + nj + a, btScalar(mass ? d.slosh->mass_kg : kPlaceholderMass_kg), btVector3(0, 0, 0),
                           a == 0 ? -1 : nw + nj + a - 1, a == 0 ? parent_to_B : btQuaternion::getIdentity(),
                           bt(Eigen::Vector3d(Eigen::Vector3d::Unit(a))), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
      }
    }
    mb->finalizeMultiDof();
    detail::configureForSpace(*mb);  // damping off, no 100 rad/s clamp, no sleeping, the gyroscopic term on
  }

  void setInitialState() {
    const auto& s = d.initial;
    auto pick = [](const std::vector<double>& v, int n, const char* what) {
      if (!v.empty() && static_cast<int>(v.size()) != n)
        throw std::invalid_argument(std::string("spatial plant: initial ") + what + " has the wrong size");
      return v.empty() ? std::vector<double>(static_cast<std::size_t>(n), 0.0) : v;
    };
    const auto wr = pick(s.wheel_rate_radps, nw, "wheel_rate_radps");
    const auto q = pick(s.joint_angle_rad, nj, "joint_angle_rad");
    const auto qd = pick(s.joint_rate_radps, nj, "joint_rate_radps");
    const Eigen::Matrix3d R_WB =
        Eigen::Quaterniond(s.base_orientation[0], s.base_orientation[1], s.base_orientation[2], s.base_orientation[3])
            .normalized()
            .toRotationMatrix();
    const Eigen::Matrix3d R_WC = R_WB * base.Q;  // the base's principal frame
    mb->setBasePos(bt(v3(s.base_position_m)));
    mb->setWorldToBaseRot(btRotation(R_WC.transpose()));
    mb->setBaseVel(bt(v3(s.base_velocity_mps)));
    mb->setBaseOmega(bt(v3(s.base_angular_velocity_W_radps)));
    for (int k = 0; k < nw; ++k) mb->setJointVel(k, btScalar(wr[static_cast<std::size_t>(k)]));
    for (int i = 0; i < nj; ++i) {
      mb->setJointPos(nw + i, btScalar(q[static_cast<std::size_t>(i)]));
      mb->setJointVel(nw + i, btScalar(qd[static_cast<std::size_t>(i)]));
    }
    if (d.slosh)
      for (int a = 0; a < 2; ++a) mb->setJointPos(nw + nj + a, btScalar(d.slosh->initial_displacement_m[static_cast<std::size_t>(a)]));
  }

  void checkFinite() const {
    using detail::kMaxPos_m, detail::kMaxVel_mps, detail::kMaxRate_radps;
    const double t_s = static_cast<double>(steps) * d.step_s;
    static const char* const kAxis[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      detail::checkBound(t_s, "base position", -1, kAxis[a], mb->getBasePos()[a], kMaxPos_m);
      detail::checkBound(t_s, "base velocity", -1, kAxis[a], mb->getBaseVel()[a], kMaxVel_mps);
      detail::checkBound(t_s, "base rate", -1, kAxis[a], mb->getBaseOmega()[a], kMaxRate_radps);
    }
    for (int k = 0; k < nw + nj; ++k)
      detail::checkBound(t_s, k < nw ? "wheel" : "joint", k < nw ? k + 1 : k - nw + 1, "rate_radps",
                         mb->getJointVel(k), kMaxRate_radps);
    for (int a = 0; a < 3 && d.slosh; ++a) {
      detail::checkBound(t_s, "slosh displacement", -1, kAxis[a], mb->getJointPos(nw + nj + a), kMaxPos_m);
      detail::checkBound(t_s, "slosh velocity", -1, kAxis[a], mb->getJointVel(nw + nj + a), kMaxVel_mps);
    }
    for (int a = 0; a < 3 && target; ++a) {
      detail::checkBound(t_s, "target position", -1, kAxis[a], target->getBasePos()[a], kMaxPos_m);
      detail::checkBound(t_s, "target velocity", -1, kAxis[a], target->getBaseVel()[a], kMaxVel_mps);
      detail::checkBound(t_s, "target rate", -1, kAxis[a], target->getBaseOmega()[a], kMaxRate_radps);
    }
  }
};

SpatialPlant::SpatialPlant(const SpatialDescription& description, const PlantOptions& options)
    : impl_(std::make_unique<Impl>(description, options)) {}
SpatialPlant::~SpatialPlant() = default;

void SpatialPlant::setTorques(const std::vector<double>& wheel_Nm, const std::vector<double>& joint_Nm) {
  if (wheel_Nm.size() != impl_->command.wheel_torque_Nm.size() ||
      joint_Nm.size() != impl_->command.joint_torque_Nm.size())
    throw std::invalid_argument("spatial plant: torques have the wrong number of wheels or joints");
  for (const double t : wheel_Nm)
    if (!std::isfinite(t)) throw DivergenceError("controller output is not finite: a wheel torque");
  for (const double t : joint_Nm)
    if (!std::isfinite(t)) throw DivergenceError("controller output is not finite: a joint torque");
  impl_->command.wheel_torque_Nm = wheel_Nm;
  impl_->command.joint_torque_Nm = joint_Nm;
}

void SpatialPlant::step() {
  Impl& m = *impl_;
  m.drives->apply(m.command, *m.mb);  // the wheels' and the joints' torques, through their drives' limits
  if (m.d.slosh)  // the spring-damper on each axis of the relative displacement (a force on a prismatic joint)
    for (int a = 0; a < 3; ++a) {
      const int k = m.nw + m.nj + a;
      m.mb->addJointTorque(k, btScalar(-m.d.slosh->stiffness_Npm * m.mb->getJointPos(k) -
                                       m.d.slosh->damping_Nspm * m.mb->getJointVel(k)));
    }
  m.applyContact();
  if (m.gripper) m.gripper->beforeStep();
  const btScalar dt = btScalar(m.d.step_s);
  if (m.step_directly) {
    m.direct_step(*m.mb, dt);
    if (m.target) m.direct_step(*m.target, dt);
  } else {
    m.world.stepSimulation(dt, 0, dt);  // maxSubSteps = 0: exactly one step of dt
  }
  ++m.steps;
  m.checkFinite();
  m.computeContact();
  m.updateGripper();
}

void SpatialPlant::setGripperClose(bool close) {
  if (impl_->gripper) impl_->gripper->command(close, impl_->steps);
}

std::vector<double> SpatialPlant::massMatrix() const {
  if (impl_->d.slosh) throw std::logic_error("spatial plant: massMatrix() covers the rigid chaser only (slosh off)");
  // Bullet's [ω, v, wheels, joints] (W for the base: the base's Bullet frame is at its CoM) to [v, ω, wheels, joints].
  const int n = 6 + impl_->mb->getNumDofs();
  std::vector<int> index = {3, 4, 5, 0, 1, 2};
  for (int k = 6; k < n; ++k) index.push_back(k);
  return detail::reorder(detail::bulletMassMatrix(*impl_->mb), n, index);
}

bool SpatialPlant::stepsDirectly() const { return impl_->step_directly; }

double SpatialPlant::time_s() const { return static_cast<double>(impl_->steps) * impl_->d.step_s; }

SpatialPlantState SpatialPlant::state() const {
  const Impl& m = *impl_;
  btMultiBody& mb = *m.mb;
  SpatialPlantState s;
  s.t_s = time_s();
  const int n = mb.getNumLinks();
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(n + 1);
  local_origin.resize(n + 1);
  mb.forwardKinematics(world_to_local, local_origin);
  std::vector<btVector3> omega(static_cast<std::size_t>(n + 1)), vel(static_cast<std::size_t>(n + 1));
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  // Body b's principal frame in W (index 0: the base, k + 1: Bullet link k), its CoM and its velocities in W.
  auto R_WC = [&](int b) { return Eigen::Matrix3d(eig(world_to_local[b]).transpose()); };
  auto com = [&](int b) { return eig(local_origin[b]); };
  auto omegaW = [&](int b) { return Eigen::Vector3d(R_WC(b) * eig(omega[static_cast<std::size_t>(b)])); };
  auto velW = [&](int b) { return Eigen::Vector3d(R_WC(b) * eig(vel[static_cast<std::size_t>(b)])); };
  const Eigen::Matrix3d R_WB = R_WC(0) * m.base.Q.transpose();
  s.base = pose(com(0), R_WB);
  const Eigen::Vector3d vb = velW(0), wb = omegaW(0);
  s.base_velocity_mps = {vb.x(), vb.y(), vb.z()};
  s.base_angular_velocity_W_radps = {wb.x(), wb.y(), wb.z()};
  for (int k = 0; k < m.nw; ++k) {
    s.wheel_angle_rad.push_back(mb.getJointPos(k));
    s.wheel_rate_radps.push_back(mb.getJointVel(k));
  }
  Eigen::Matrix3d R_WL = R_WB;
  Eigen::Vector3d p_L = com(0);
  for (int i = 0; i < m.nj; ++i) {
    const int b = m.nw + i + 1;
    s.joint_angle_rad.push_back(mb.getJointPos(m.nw + i));
    s.joint_rate_radps.push_back(mb.getJointVel(m.nw + i));
    const BodyFrame& f = m.links[static_cast<std::size_t>(i)];
    R_WL = R_WC(b) * f.Q.transpose();        // the link frame from its principal frame
    p_L = com(b) - R_WL * f.com;             // its origin (the joint) from its CoM
    s.link.push_back(pose(p_L, R_WL));
  }
  s.ee = pose(p_L + R_WL * v3(m.d.ee_position_last_m), R_WL * m3(m.d.ee_rotation_last));
  // Momentum, body by body, with the masses Bullet integrates (a massless wheel's placeholder taken from the base) and
  // the bodies' tensors.
  Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
  auto add = [&](double mass, const Eigen::Matrix3d& I_W, const Eigen::Vector3d& c, const Eigen::Vector3d& v,
                 const Eigen::Vector3d& w) {
    const Eigen::Vector3d p = mass * v, orbital = c.cross(p), spin = I_W * w;
    s.kinetic_energy_J += 0.5 * mass * v.squaredNorm() + 0.5 * w.dot(I_W * w);
    P += p;
    L += orbital + spin;
    s.momentum_scale_Ns += p.norm();
    s.angular_momentum_scale_Nms += orbital.norm() + spin.norm();
  };
  add(mb.getBaseMass(), R_WB * m.base.inertia * R_WB.transpose(), com(0), vb, wb);
  for (int k = 0; k < m.nw; ++k) {
    const Eigen::Matrix3d R_WW = R_WC(k + 1);  // the wheel's frame is its principal frame
    const auto& w = m.d.wheels[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d I_W =
        R_WW * Eigen::Vector3d(transverse(w), transverse(w), w.spin_inertia_kgm2).asDiagonal() * R_WW.transpose();
    add(mb.getLinkMass(k), I_W, com(k + 1), velW(k + 1), omegaW(k + 1));
  }
  for (int i = 0; i < m.nj; ++i) {
    const int b = m.nw + i + 1;
    const BodyFrame& f = m.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d R_WLi = R_WC(b) * f.Q.transpose();
    add(f.mass, R_WLi * f.inertia * R_WLi.transpose(), com(b), velW(b), omegaW(b));
  }
  if (m.d.slosh) {  // the carriages' placeholders and the point mass (no rotational inertia)
    s.has_slosh = true;
    for (int a = 0; a < 3; ++a) {
      const int k = m.nw + m.nj + a;
      s.slosh_displacement_m[static_cast<std::size_t>(a)] = mb.getJointPos(k);
      s.slosh_velocity_mps[static_cast<std::size_t>(a)] = mb.getJointVel(k);
      add(mb.getLinkMass(k), Eigen::Matrix3d::Zero(), com(k + 1), velW(k + 1), omegaW(k + 1));
      s.slosh_potential_J += 0.5 * m.d.slosh->stiffness_Npm * mb.getJointPos(k) * mb.getJointPos(k);
    }
  }
  if (m.target) {
    const btMultiBody& t = *m.target;
    const Eigen::Matrix3d R_WT = eig(t.getWorldToBaseRot()).transpose() * m.target_frame.Q.transpose();
    const Eigen::Vector3d c = eig(t.getBasePos()), v = eig(t.getBaseVel()), w = eig(t.getBaseOmega());
    s.has_target = true;
    s.target = pose(c, R_WT);
    s.target_velocity_mps = {v.x(), v.y(), v.z()};
    s.target_angular_velocity_W_radps = {w.x(), w.y(), w.z()};
    add(t.getBaseMass(), R_WT * m.target_frame.inertia * R_WT.transpose(), c, v, w);
  }
  s.wheel_torque_applied_Nm = m.drives->wheelApplied();
  s.joint_torque_applied_Nm = m.drives->jointApplied();
  s.wheel_torque_saturated = m.drives->wheelSaturated();
  s.wheel_speed_saturated = m.drives->wheelSpeedSaturated();
  s.joint_torque_saturated = m.drives->jointSaturated();
  if (m.gripper) {
    s.gripper_state = static_cast<int>(m.gripper->state());
    s.gripper_closure = m.gripper->closure();
    s.grasp_time_s = m.gripper->graspTime_s();
    const btVector3 &f = m.gripper->forceOnTarget(), &t = m.gripper->torqueOnTarget();
    s.grasp_force_W_N = {f.x(), f.y(), f.z()};
    s.grasp_torque_Nm = {t.x(), t.y(), t.z()};
  }
  if (m.in_contact) {
    const btVector3& f = m.force_on_ee;
    s.contact_force_N = f.dot(m.contact_normal);
    s.contact_force_W_N = {-f.x(), -f.y(), -f.z()};  // EE on target: minus the force on the EE
    s.contact_point_W_m = {m.contact_point.x(), m.contact_point.y(), m.contact_point.z()};
    // About the EE point: the lever from it to where the force acts.
    const btVector3 lever = m.contact_point - btVector3(s.ee.position_m[0], s.ee.position_m[1], s.ee.position_m[2]);
    const btVector3 moment = lever.cross(-f);
    s.contact_moment_W_Nm = {moment.x(), moment.y(), moment.z()};
  }
  s.momentum_Ns = {P.x(), P.y(), P.z()};
  s.angular_momentum_Nms = {L.x(), L.y(), L.z()};
  return s;
}

}  // namespace ccsim::plant
