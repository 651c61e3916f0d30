#include "ccsim/control/capture_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ccsim/control/trajectory.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/payload.hpp"

namespace ccsim::control {
ImpedanceGains robustContactGains(double mass_ratio, double damping_ratio, double target_mass_kg, double k_e,
                                  double b_e) {
  ImpedanceGains g;
  g.m_d = mass_ratio * target_mass_kg;
  const double wn = std::sqrt(k_e / g.m_d);
  g.k_p = 0;  // ω_n² m_d − k_e at the smallest mass for ω_n
  g.k_d = std::max(0.0, 2 * damping_ratio * wn * g.m_d - b_e);
  return g;
}

CaptureController::CaptureController(const scenario::Scenario& s)
    : believed_(model::believedSystem(s)),
      capture_(s.controller.capture),
      path_(s.trajectory),
      model_(model::Model::build(model::describe(believed_))),
      data_(model_),
      alloc_(model_, {s.controller.ccc_robust.wheel_torque_hold == "average", true}),
      wheel_alloc_(model_.nControlled(), model_.nActuators()),
      rendezvous_(s.controller.rendezvous.enabled),
      rv_(s.controller.rendezvous),
      sv_(s.controller.supervisor),
      fixture_(FixtureModel::fromScenario(believed_, s.trajectory, s.system.target.angle_rad)),
      reach_(believed_, s.controller.rendezvous.reach_margin_m),
      sup_([&] {
        SupervisorLimits l;
        l.max_retries = s.controller.supervisor.max_retries;
        l.settle_s = s.controller.rendezvous.settle_s;
        l.saturation_s = s.controller.supervisor.saturation_s;
        l.rigidise_s = s.controller.rendezvous.rigidise_s;
        l.brakes = s.system.arm.brakes.enabled;
        return l;
      }()) {
  if (model_.dimension() != model::Dimension::Planar)
    throw std::invalid_argument("ccc_robust: wired for planar systems");
  const auto& c = s.controller;
  const auto& rob = c.ccc_robust;
  attitude_ = pdGains(c.attitude.damping_ratio, c.attitude.natural_frequency_radps);
  free_ = freeSpaceGains(c.ccc.free_space.damping_ratio, c.ccc.free_space.natural_frequency_radps,
                         c.ccc.free_space_mass_kg);
  target_mass_kg_ = believed_.target.mass_kg;
  target_inertia_kgm2_ = believed_.target.inertia_kgm2;
  normal_ = robustContactGains(rob.contact_mass_ratio, rob.contact_damping_ratio, target_mass_kg_,
                               believed_.contact.stiffness_Npm, believed_.contact.damping_Nspm);
  tangent_ = pdGains(c.ccc.contact.damping_ratio, c.ccc.contact.natural_frequency_radps);
  f_d_ = rob.desired_force_N;
  ramp_s_ = rob.force_ramp_s;
  rob_authority_ = rob.wheel_authority;
  threshold_ = rob.contact_threshold_N;
  latch_s_ = rob.contact_latch_s;
  v_app_ = rob.approach_speed_mps;
  release_s_ = rob.approach_release_s;
  gap_m_ = rob.contact_gap_m;
  k_i_ = rob.force_integral_per_s;
  dt_s_ = 1.0 / c.manipulator_rate_hz;
  force_rate_ = rob.normal_rate == "force";
  k_e_ = believed_.contact.stiffness_Npm;
  use_target_accel_ = rob.target_acceleration == "estimate";
  contact_point_T_ = Eigen::Vector2d(believed_.target.contact_point_m[0], believed_.target.contact_point_m[1]);
  contact_normal_T_ = Eigen::Vector2d(believed_.target.contact_normal[0], believed_.target.contact_normal[1]);
  contact_angle_offset_ = s.trajectory.ee_goal_angle_rad - s.system.target.angle_rad;
  goal_ = Eigen::Vector3d(s.trajectory.ee_goal_m[0], s.trajectory.ee_goal_m[1], s.trajectory.ee_goal_angle_rad);

  const int nz = model_.nControlled(), nt = model_.nTask(), nw = model_.nWheels(), nj = model_.nJoints();
  for (Eigen::VectorXd* v : {&z_, &z_dot_, &u_, &q_contr_, &e_, &wheel_rhs_}) v->setZero(nz);
  wheel_x_.setZero(model_.nActuators());
  x_d_.setZero(nt);
  v_q_.setZero(model_.nv());
  force_.setZero(nt);
  state_.q_rw.setZero(nw);
  state_.qd_rw.setZero(nw);
  state_.q.setZero(nj);
  state_.qd.setZero(nj);
  targets_.ee_pose.assign(static_cast<std::size_t>(nt), 0.0);
  targets_.ee_error.assign(static_cast<std::size_t>(nt), 0.0);
  targets_.joint_angle_rad.assign(static_cast<std::size_t>(nj), 0.0);
  target_radius_m_ = 0.5 * std::hypot(believed_.target.size_m[0], believed_.target.size_m[1]);
  {  // recoilled(): κ = Σ mᵢ sᵢ / M
    double length = 0, along = 0, weighted = 0, mass = believed_.base.mass_kg;
    for (const auto& l : believed_.arm.links) length += l.joint_to_com_m + l.com_to_next_m;
    for (const auto& l : believed_.arm.links) {
      weighted += l.mass_kg * (along + l.joint_to_com_m) / length;
      along += l.joint_to_com_m + l.com_to_next_m;
      mass += l.mass_kg;
    }
    recoil_ratio_ = length > 0 ? weighted / mass : 0;
  }
  mbb_.setZero(3 + nw, 3 + nw);
  mbb_ldlt_ = Eigen::LDLT<Eigen::MatrixXd>(3 + nw);
  unit_rw_.setZero(3 + nw);
  targets_.outcome = outcomeName(CaptureOutcome::Pending);
}

void CaptureController::update(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  if (static_cast<int>(r.joint_angle_rad.size()) != nj || static_cast<int>(r.wheel_rate_radps.size()) != nw)
    throw std::invalid_argument("ccc_robust: readings have the wrong number of joints or wheels");
  out.wheel_torque_Nm.resize(static_cast<std::size_t>(nw));
  out.joint_torque_Nm.resize(static_cast<std::size_t>(nj));
  measure(r);
  if (rendezvous_) {
    rendezvousTick(r, spacecraft_tick, out);
    return;
  }
  // The path mode has no supervisor's fault responses, but the same safety bound: a joint rate estimate beyond it or a
  // non-finite command aborts to the safe hold (a divergence of the law's making becomes a named outcome).
  if (!path_aborted_ && phase_ != Captured && phase_ != Missed) {
    double max_rate = 0;
    for (double w : r.joint_rate_radps) max_rate = std::max(max_rate, std::fabs(w));
    path_aborted_ = max_rate > sv_.max_joint_rate_radps || !alloc_.qC().allFinite();
  }
  if (path_aborted_) {
    abortToSafeHold(r, out);
    return;
  }

  // The gripper's switches end the contact phases.
  if ((phase_ == Grasping || phase_ == Contact) && r.gripper_holding) startStabilisation(r);
  if (phase_ == Grasping && r.gripper_missed) {
    phase_ = Missed;
    startStabilisation(r);
  }
  if (phase_ == Captured || phase_ == Missed) {
    stabilise(r, spacecraft_tick, out);
    targets_.phase = phase_;
    targets_.outcome = outcomeName(phase_ == Captured ? CaptureOutcome::Captured : CaptureOutcome::Missed);
    targets_.outcome_reason = phase_ == Missed ? "the gripper closed on nothing" : "";
    return;
  }

  const bool in_contact = detectContact(r);
  if (phase_ == Free && in_contact) phase_ = Contact;
  // The final approach starts where the path ends.
  if (phase_ == Free && r.t_s >= path_.start_s + path_.duration_s) approaching_ = true;

  if (phase_ == Free && !approaching_)
    freeLaw(r);
  else
    contactLaw(r, in_contact, v_app_);

  // The grasp condition, from the controller's own estimates: contact held without a break for the window, the
  // EE nearly at rest on the face (normal speed) and on the contact point (tangential offset).
  if (phase_ == Contact && in_contact && r.t_s - streak_start_s_ >= capture_.window_s &&
      std::fabs(normal_speed_) < capture_.max_normal_speed_mps &&
      std::fabs(tangential_offset_) < capture_.max_tangential_offset_m)
    phase_ = Grasping;
  if (phase_ == Contact && !in_contact) phase_ = Free;  // lost: back to the final approach
  out.gripper_close = phase_ == Grasping;
  targets_.outcome = outcomeName(phase_ == Missed ? CaptureOutcome::Missed : CaptureOutcome::Pending);

  allocate(data_, spacecraft_tick);
  if (commandUnsafe()) {  // near a singularity the reduced dynamics ask for unbounded torques: the safe hold instead
    path_aborted_ = true;
    abortToSafeHold(r, out);
    return;
  }
  pathCommand(out);
}

// The model at the measured (estimated) state, as the CCC does (docs/control.md, point 9). After the grasp the stack's
// model serves (stabilise); the arm's is evaluated up to the tick of the grasp, whose payload is placed with it
// (startStabilisation).
void CaptureController::measure(const ports::SensorReadings& r) {
  z_base_ << r.base_position_m[0], r.base_position_m[1];
  state_.setPlanar(r.base_position_m[0], r.base_position_m[1], r.base_angle_rad, r.base_velocity_mps[0],
                   r.base_velocity_mps[1], r.base_rate_radps, r.wheel_rate_radps, r.joint_angle_rad, r.joint_rate_radps);
  const bool stacked = phase_ == Captured || phase_ == Missed;
  if (!stacked) model::computeReduced(model_, data_, state_);
  if (!started_) {
    x_in_ = Eigen::Vector3d(r.ee_position_m[0], r.ee_position_m[1], r.ee_angle_rad);
    theta_b_d_ = r.base_angle_rad;
    started_ = true;
  }
  z_ << r.base_angle_rad, r.ee_position_m[0], r.ee_position_m[1], r.ee_angle_rad;
  v_q_ << r.base_velocity_mps[0], r.base_velocity_mps[1], r.base_rate_radps, state_.qd_rw, state_.qd;
  z_dot_(0) = r.base_rate_radps;
  if (!stacked) z_dot_.tail(3).noalias() = data_.J_e * v_q_;
}

void CaptureController::abortToSafeHold(const ports::SensorReadings& r, ports::ActuatorCommand& out) {
  safeHold(r, out);
  targets_.phase = static_cast<int>(CapturePhase::Aborted);
  targets_.outcome = outcomeName(CaptureOutcome::Aborted);
  targets_.outcome_reason = "a commanded torque or rate beyond its safety bound";
}

// Contact: the measured force above the noise threshold, latched for contact_latch_s (point 7). A reading above the
// threshold counts only with the EE within contact_gap_m of the face by the cameras: the magnitude of the F/T noise
// exceeds 5σ once in ~3e5 samples (Rayleigh), i.e. in ~4 % of 12 s runs, and the contact law pulled from 12 cm away
// is a kick (measured: seed 4 of fig5b's noise).
bool CaptureController::detectContact(const ports::SensorReadings& r) {
  force_ << r.contact_force_W_N[0], r.contact_force_W_N[1], 0.0;
  const bool touching_now = r.contact_force_N > threshold_ && faceGap(r) < gap_m_;
  if (!touching_now) force_.setZero();
  return latchTouch(r, touching_now);
}

bool CaptureController::latchTouch(const ports::SensorReadings& r, bool touching_now) {
  if (touching_now) {
    if (last_touch_s_ < 0 || r.t_s - last_touch_s_ > latch_s_) streak_start_s_ = r.t_s;
    last_touch_s_ = r.t_s;
  }
  return last_touch_s_ >= 0 && r.t_s - last_touch_s_ <= latch_s_;
}

void CaptureController::pathCommand(ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = alloc_.qC()[w];
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = alloc_.qC()[nw + j];
  targets_.phase = phase_;
  targets_.base_angle_rad = theta_b_d_;
  for (int i = 0; i < 3; ++i) {
    targets_.ee_pose[static_cast<std::size_t>(i)] = x_d_(i);
    targets_.ee_error[static_cast<std::size_t>(i)] = e_(1 + i);
  }
  targets_.contact_weight = (phase_ == Free && !approaching_) ? 0.0 : 1.0;
  targets_.desired_force_N = targets_.contact_weight * f_d_;
}

// A command the drives must not be given: not finite, or a torque beyond supervisor.max_command_Nm.
bool CaptureController::commandUnsafe() const {
  return !alloc_.qC().allFinite() || alloc_.qC().cwiseAbs().maxCoeff() > sv_.max_command_Nm;
}

// The EE's distance before the target's face along its normal, by the cameras (negative: past the face).
double CaptureController::faceGap(const ports::SensorReadings& r) const {
  const Eigen::Vector2d rc = rotate(r.target_angle_rad, contact_point_T_);
  const Eigen::Vector2d n = rotate(r.target_angle_rad, contact_normal_T_);
  const Eigen::Vector2d p_c = Eigen::Vector2d(r.target_position_m[0], r.target_position_m[1]) + rc;
  return (p_c - Eigen::Vector2d(r.ee_position_m[0], r.ee_position_m[1])).dot(n);
}

// Free space: the CCC's path law (eq. 57 with the sign fixed, eqs. 58–60), no force terms.
void CaptureController::freeLaw(const ports::SensorReadings& r) {
  have_prev_force_ = false;  // the force rate restarts from the next contact-law tick
  const Scaling sc = quinticScaling(r.t_s, path_.start_s, path_.duration_s);
  const Eigen::Vector3d span = goal_ - x_in_;
  x_d_ = x_in_ + sc.s * span;
  x_d_(2) = z_(3) + std::remainder(x_d_(2) - z_(3), 2 * M_PI);
  e_(0) = std::remainder(z_(0) - theta_b_d_, 2 * M_PI);
  e_.tail(3) = z_.tail(3) - x_d_;
  e_(3) = std::remainder(e_(3), 2 * M_PI);
  u_(0) = -attitude_.k_d * z_dot_(0) - attitude_.k_p * e_(0);
  for (int i = 0; i < 3; ++i) {
    const double edot = z_dot_(1 + i) - sc.s_dot * span(i);
    u_(1 + i) = sc.s_ddot * span(i) + (-free_.k_d * edot - free_.k_p * e_(1 + i)) / free_.m_d;
  }
  q_contr_.noalias() = data_.M_bar_star * u_;
  q_contr_ += data_.c_bar_star;
}

// The final approach and contact: the target's contact point as x_e,d (eq. 63), its velocity and acceleration
// fed forward, the normal as a force loop with the virtual mass m_n, the tangent and angle as unit-mass PDs.
void CaptureController::contactLaw(const ports::SensorReadings& r, bool touching, double v_approach,
                                   const Eigen::Vector2d& a_kin) {
  const double theta_t = r.target_angle_rad, w_t = r.target_rate_radps;
  const Eigen::Vector2d rc = rotate(theta_t, contact_point_T_);
  const Eigen::Vector2d n = rotate(theta_t, contact_normal_T_);
  const Eigen::Vector2d t(-n.y(), n.x());
  const Eigen::Vector2d p_c = Eigen::Vector2d(r.target_position_m[0], r.target_position_m[1]) + rc;
  const Eigen::Vector2d v_c = Eigen::Vector2d(r.target_velocity_mps[0], r.target_velocity_mps[1]) +
                              w_t * Eigen::Vector2d(-rc.y(), rc.x());
  Eigen::Vector2d a_c = Eigen::Vector2d::Zero();
  double alpha_t = 0;
  if (use_target_accel_) {
    alpha_t = r.target_angular_acceleration_radps2;
    a_c = Eigen::Vector2d(r.target_acceleration_mps2[0], r.target_acceleration_mps2[1]) +
          alpha_t * Eigen::Vector2d(-rc.y(), rc.x()) - w_t * w_t * rc;
    if (r.target_acceleration_mps2[0] == 0 && r.target_acceleration_mps2[1] == 0 && touching)  // no estimator
      a_c = Eigen::Vector2d(force_(0), force_(1)) / target_mass_kg_;
  }
  if (rendezvous_) a_c += a_kin;
  x_d_ << p_c.x(), p_c.y(), theta_t + contact_angle_offset_;
  x_d_(2) = z_(3) + std::remainder(x_d_(2) - z_(3), 2 * M_PI);
  e_(0) = std::remainder(z_(0) - theta_b_d_, 2 * M_PI);
  e_.tail(3) = z_.tail(3) - x_d_;
  e_(3) = std::remainder(e_(3), 2 * M_PI);
  const Eigen::Vector2d e_xy(e_(1), e_(2));
  const Eigen::Vector2d edot_xy = Eigen::Vector2d(z_dot_(1), z_dot_(2)) - v_c;
  normal_speed_ = edot_xy.dot(n);  // the grasp condition's, by the cameras (update)
  tangential_offset_ = e_xy.dot(t);
  const double edot_theta = z_dot_(3) - w_t;
  const Eigen::Vector2d F(force_(0), force_(1));
  // The relative normal speed: in contact, from the force, δ̇ = Ḟ_n / k_e (F = k_e δ + b_e δ̇; b_e/k_e = 1e-4 s), which
  // does not depend on the target's believed mass. From the cameras' (estimated) EE and target velocities it does:
  // the target's filter is driven by F/m_t, and with m_t believed 10 % light its velocity ran ahead by ~1e-3 m/s per
  // newton, which K_dn ≈ 1.1e4 N s/m fed back as ~10 N per newton: the force grew e-fold every ~0.1 s (measured).
  const double f_n_raw = Eigen::Vector2d(r.contact_force_W_N[0], r.contact_force_W_N[1]).dot(n);
  double edot_n = edot_xy.dot(n);
  if (force_rate_ && touching && have_prev_force_) edot_n = (f_n_raw - prev_force_n_) / (k_e_ * dt_s_);
  prev_force_n_ = f_n_raw;
  have_prev_force_ = true;
  // Towards the face at v_app until the touch; from the touch the reference decays to zero over approach_release_s
  // (a step to zero would ask for K_dn v_app of force at once: 5.7 N at 0.5 mm/s, and the face separates).
  const double v_ref = !touching ? v_approach : v_approach * std::exp(-(r.t_s - streak_start_s_) / release_s_);
  // The force's slow integral corrects what the model's errors do to the realised acceleration (ΔF = m_n Δa).
  // The desired force, ramped from the touch over force_ramp_s (0: a step): the moment of the push about the chaser's
  // CoM then grows at a pace the 10 Hz wheel loop follows (docs/control.md, "Rendezvous").
  double f_ref = ramp_s_ > 0 && touching ? f_d_ * std::min(1.0, (r.t_s - streak_start_s_) / ramp_s_) : f_d_;
  if (rendezvous_) f_ref = std::min(f_ref, authorityForce(p_c, n));
  f_ref_ = f_ref;
  if (touching)
    force_integral_ = std::clamp(force_integral_ + k_i_ * (f_ref - F.dot(n)) * dt_s_, -f_d_, 2 * f_d_);
  else
    force_integral_ = 0;
  const double u_n = a_c.dot(n) + (-normal_.k_d * (edot_n - v_ref) - normal_.k_p * e_xy.dot(n) - F.dot(n) + f_ref +
                                   force_integral_) / normal_.m_d;
  const double u_t = a_c.dot(t) - tangent_.k_d * edot_xy.dot(t) - tangent_.k_p * e_xy.dot(t);
  u_(0) = -attitude_.k_d * z_dot_(0) - attitude_.k_p * e_(0);
  u_(1) = u_n * n.x() + u_t * t.x();
  u_(2) = u_n * n.y() + u_t * t.y();
  u_(3) = alpha_t - tangent_.k_d * edot_theta - tangent_.k_p * e_(3);
  q_contr_.noalias() = data_.M_bar_star * u_;
  q_contr_ += data_.c_bar_star;
  q_contr_.noalias() += data_.Je_bar_star_T * force_;  // cancel the contact force (eq. 38, point 16)
}

// eq. 51 with the multi-rate hold (point 11). average: on spacecraft ticks the wheel torque solves the attitude row
// against the joint torques' mean over the hold just ended (the arm's reaction it will most likely see next),
// instead of this tick's joint torques, which carry the contact loop's fast terms into a torque held for 100 ms.

namespace {
// The EE pose in the base frame: position of the EE point from the base CoM, and the EE angle from the base's.
Eigen::Vector3d relativePose(const Eigen::Vector3d& z_ee, const Eigen::Vector2d& p_b, double theta_b) {
  const Eigen::Vector2d r = rotate(-theta_b, Eigen::Vector2d(z_ee.x(), z_ee.y()) - p_b);
  return {r.x(), r.y(), std::remainder(z_ee.z() - theta_b, 2 * M_PI)};
}
}  // namespace

// The grasp: from here on the law is the MBPD structure (eqs. 81–84) on the stack's reduced dynamics — the target
// on the last link as the controller believes it — holding the EE at rest relative to the base (then moving it to
// the hold pose), with the attitude held; the contact force is internal to the stack now and no longer fed forward.
void CaptureController::startStabilisation(const ports::SensorReadings& r) {
  if (phase_ != Missed) phase_ = Captured;
  grasp_s_ = r.t_s;
  const bool carry = phase_ == Captured;
  stack_ = std::make_unique<model::Model>(model::Model::build(
      carry ? model::withPayload(model_, data_, Eigen::Vector3d(r.target_position_m[0], r.target_position_m[1], 0),
                                 target_mass_kg_, target_inertia_kgm2_)
            : model_.description()));
  stack_data_ = std::make_unique<model::Data>(*stack_);
  const Eigen::Vector2d p_b(r.base_position_m[0], r.base_position_m[1]);
  rel_grasp_ = relativePose(z_.tail(3), p_b, r.base_angle_rad);
  // The EE's velocity relative to the base frame at the grasp (a moving fixture's), in the base frame.
  {
    const double wb = r.base_rate_radps;
    const Eigen::Vector2d r_W = z_.segment<2>(1) - p_b;
    const Eigen::Vector2d v_rel_W = z_dot_.segment<2>(1) - Eigen::Vector2d(r.base_velocity_mps[0], r.base_velocity_mps[1]) -
                                    wb * Eigen::Vector2d(-r_W.y(), r_W.x());
    const Eigen::Vector2d v_B = rotate(-r.base_angle_rad, v_rel_W);
    rel_v0_ << v_B.x(), v_B.y(), z_dot_(3) - wb;
  }
  rel_hold_ = rel_grasp_;
  if (!capture_.hold_joint_angles_rad.empty()) {  // the hold pose's EE in the base frame, from the joint angles
    model::State held = state_;
    held.p_WB.setZero();
    held.q_WB.setIdentity();
    for (int j = 0; j < model_.nJoints(); ++j) held.q[j] = capture_.hold_joint_angles_rad[static_cast<std::size_t>(j)];
    model::forwardKinematics(*stack_, *stack_data_, held);
    rel_hold_ << stack_data_->p_WE.x(), stack_data_->p_WE.y(), std::remainder(stack_data_->ee_angle_rad, 2 * M_PI);
  }
  stabilise_ = pdGains(capture_.stabilise.damping_ratio, capture_.stabilise.natural_frequency_radps);
  // The wheel hold keeps its running mean of the joint torques across the grasp: the last hold's torques are the best
  // guess of the arm's reaction over the next. Restarting it (a full allocation at the grasp's transient, held for
  // 100 ms) raised the attitude error to 0.8–3.5° in four of seven runs (measured).
}

void CaptureController::stabilise(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const int nj = model_.nJoints(), nw = model_.nWheels();
  model::computeReduced(*stack_, *stack_data_, state_);
  const model::Data& d = *stack_data_;
  // z from the cameras, as at the grasp (the model's forward kinematics carry its CoM error: 16 mm in fig5b).
  z_dot_.tail(3).noalias() = d.J_e * v_q_;
  // The desired EE pose: the base-relative pose moved along a quintic from the grasp's to the hold's.
  const Scaling sc = quinticScaling(r.t_s, grasp_s_, capture_.hold_motion_s);
  const Eigen::Vector3d span(rel_hold_.x() - rel_grasp_.x(), rel_hold_.y() - rel_grasp_.y(),
                             std::remainder(rel_hold_.z() - rel_grasp_.z(), 2 * M_PI));
  Eigen::Vector3d rel = rel_grasp_ + sc.s * span, rel_dot = sc.s_dot * span, rel_ddot = sc.s_ddot * span;
  // The relative motion at the grasp, brought to rest along a quintic over detumble_s: v = v0 (1 − S(x)), x = τ/T,
  // its position v0 T (x − (2.5x⁴ − 3x⁵ + x⁶)) and acceleration −v0 Ṡ.
  if (capture_.detumble_s > 0) {
    const double T = capture_.detumble_s, x = std::clamp((r.t_s - grasp_s_) / T, 0.0, 1.0);
    const double x2 = x * x, x3 = x2 * x, x4 = x3 * x;
    const double S = 10 * x3 - 15 * x4 + 6 * x4 * x, S_dot = (30 * x2 - 60 * x3 + 30 * x4) / T;
    rel += rel_v0_ * T * (x - (2.5 * x4 - 3 * x4 * x + x4 * x2));
    rel_dot += rel_v0_ * (1 - S);
    rel_ddot -= rel_v0_ * S_dot;
  }
  const double tb = r.base_angle_rad, wb = r.base_rate_radps;
  const Eigen::Vector2d p_b(r.base_position_m[0], r.base_position_m[1]), v_b(r.base_velocity_mps[0], r.base_velocity_mps[1]);
  const Eigen::Vector2d r_W = rotate(tb, rel.head<2>()), rdot_W = rotate(tb, rel_dot.head<2>());
  const Eigen::Vector2d p_d = p_b + r_W;
  const Eigen::Vector2d v_d = v_b + wb * Eigen::Vector2d(-r_W.y(), r_W.x()) + rdot_W;
  const Eigen::Vector2d a_d = rotate(tb, rel_ddot.head<2>());
  x_d_ << p_d.x(), p_d.y(), tb + rel.z();
  e_(0) = std::remainder(z_(0) - theta_b_d_, 2 * M_PI);
  e_(1) = z_(1) - p_d.x();
  e_(2) = z_(2) - p_d.y();
  e_(3) = std::remainder(z_(3) - x_d_(2), 2 * M_PI);
  u_(0) = -attitude_.k_d * z_dot_(0) - attitude_.k_p * e_(0);
  u_(1) = a_d.x() - stabilise_.k_d * (z_dot_(1) - v_d.x()) - stabilise_.k_p * e_(1);
  u_(2) = a_d.y() - stabilise_.k_d * (z_dot_(2) - v_d.y()) - stabilise_.k_p * e_(2);
  u_(3) = rel_ddot.z() - stabilise_.k_d * (z_dot_(3) - wb - rel_dot.z()) - stabilise_.k_p * e_(3);
  q_contr_.noalias() = d.M_bar_star * u_;
  q_contr_ += d.c_bar_star;
  allocate(d, spacecraft_tick);
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = alloc_.qC()[w];
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = alloc_.qC()[nw + j];
  out.gripper_close = true;
  targets_.base_angle_rad = theta_b_d_;
  targets_.contact_weight = 0;
  targets_.desired_force_N = 0;
  for (int i = 0; i < 3; ++i) {
    targets_.ee_pose[static_cast<std::size_t>(i)] = x_d_(i);
    targets_.ee_error[static_cast<std::size_t>(i)] = e_(1 + i);
  }
}

}  // namespace ccsim::control
