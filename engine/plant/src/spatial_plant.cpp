// The spatial plant (spatial.hpp; docs/plant.md, "The spatial plant"): the chaser, the target and the panel built; the
// public calls. How the bodies are put on their principal frames: spatial_plant_impl.hpp.
#include "spatial_plant_impl.hpp"

#include <LinearMath/btQuickprof.h>


#include "bullet_mass_matrix.hpp"
#include "configure_for_space.hpp"
#include "divergence.hpp"

namespace ccsim::plant {

using namespace spatial;

SpatialPlant::Impl::Impl(const SpatialDescription& desc, const PlantOptions& options) : d(desc) {
  btSetCustomEnterProfileZoneFunc([](const char*) {});
  btSetCustomLeaveProfileZoneFunc([] {});
  nw = static_cast<int>(d.wheels.size());
  nj = static_cast<int>(d.links.size());
  if (!(d.step_s > 0)) throw std::invalid_argument("spatial plant: step_s must be > 0");
  checkRotation(m3(d.ee_rotation_last), "the EE's rotation");
  if (nj < 1) throw std::invalid_argument("spatial plant: the arm needs a link at least");
  build();
  setInitialState();
  world.addMultiBody(mb.get());
  if (d.target) buildTarget(*d.target);
  if (d.panel) panel = std::make_unique<detail::SpatialPanel>(*d.panel, *parts.deformable, *mb, base.Q);
  computeContact();
  buildGripper();
  if (d.brakes) brakes = std::make_unique<JointBrakes>(*d.brakes, d.step_s, world, *mb, nw, nj);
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

SpatialPlant::Impl::~Impl() {
  if (target) world.removeMultiBody(target.get());
  if (mb) world.removeMultiBody(mb.get());
}

// The target on its principal axes, as every body of the chaser.
void SpatialPlant::Impl::buildTarget(const SpatialTargetDescription& t) {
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

void SpatialPlant::Impl::build() {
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

void SpatialPlant::Impl::setInitialState() {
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

void SpatialPlant::Impl::checkFinite() const {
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
  if (panel) panel->checkFinite(t_s);
}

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
  if (m.brakes && m.brakes->afterStep(m.steps)) {
    m.step_directly = false;  // their motors need the world's solver,
    // and more of its sweeps than its default 10 for the arm's seven coupled rows: with 10 a held 7-joint arm on a
    // tumbling base creeps at 7e-7 rad/s, with 50 at 1e-9 rad/s (tests/plant/spatial_brakes_test.cpp).
    m.world.getSolverInfo().m_numIterations = kBrakeSolverIterations;
  }
}

void SpatialPlant::setGripperClose(bool close) {
  if (impl_->gripper) impl_->gripper->command(close, impl_->steps);
}

void SpatialPlant::setBrakes(bool engage) {
  if (impl_->brakes) impl_->brakes->command(engage, impl_->steps);
}

std::vector<double> SpatialPlant::massMatrix() const {
  if (impl_->d.slosh || impl_->d.panel)
    throw std::logic_error("spatial plant: massMatrix() covers the rigid chaser only (slosh and panel off)");
  // Bullet's [ω, v, wheels, joints] (W for the base: the base's Bullet frame is at its CoM) to [v, ω, wheels, joints].
  const int n = 6 + impl_->mb->getNumDofs();
  std::vector<int> index = {3, 4, 5, 0, 1, 2};
  for (int k = 6; k < n; ++k) index.push_back(k);
  return detail::reorder(detail::bulletMassMatrix(*impl_->mb), n, index);
}

bool SpatialPlant::stepsDirectly() const { return impl_->step_directly; }

double SpatialPlant::time_s() const { return static_cast<double>(impl_->steps) * impl_->d.step_s; }

}  // namespace ccsim::plant
