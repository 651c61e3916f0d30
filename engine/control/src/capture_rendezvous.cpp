// ccc_robust with controller.rendezvous: the capture of a moving fixture under the supervisor (docs/control.md,
// "Rendezvous with a moving fixture" and "Supervisor"). The contact law, the grasp and the stabilisation are the
// path mode's (capture_law.cpp); what differs is where the free-space motion goes and who decides the phase.
#include <algorithm>
#include <cmath>

#include "ccsim/control/capture_law.hpp"

namespace ccsim::control {
namespace {

// Consecutive ticks of a force above the threshold that make a collision wherever the EE is: the F/T noise
// exceeds 5σ in magnitude once in ~3e5 samples, three ticks in a row once in ~1e16.
constexpr int kCollisionTicks = 3;
// A plan (the approach's duration, leaving the park) needs the fixture this much further inside the reach than the
// margin, and a plan in progress is abandoned only this much outside it: the prediction moves by millimetres as the
// base recoils from the arm and the target's estimate converges, and the decision must not flap on the boundary.
constexpr double kReachHysteresis_m = 0.01;
constexpr double kEstimateSettle_s = 0.5;

}  // namespace

// The push the wheel can balance (rendezvous with actuator limits): the force along n at p_c has the moment
// |(p_c − c) × n| F about the chaser's CoM c, which the wheel must take to hold the attitude (thrusters off). The law
// asks for at most wheel_authority of the wheel's torque limit, and never less than 3 contact thresholds (below that
// the touch is not told from the noise). Without limits the drives give any torque: f_d.
double CaptureController::authorityForce(const Eigen::Vector2d& p_c, const Eigen::Vector2d& n) const {
  if (!believed_.actuators.limits || believed_.wheels.empty()) return f_d_;
  double m = believed_.base.mass_kg;
  Eigen::Vector2d c = m * z_base_;
  for (std::size_t i = 0; i < believed_.arm.links.size(); ++i) {
    const double m_i = believed_.arm.links[i].mass_kg;
    c += m_i * data_.p_W_com[i].head<2>();
    m += m_i;
  }
  c /= m;
  const Eigen::Vector2d d = p_c - c;
  const double arm_m = std::fabs(d.x() * n.y() - d.y() * n.x());
  const double limit = rob_authority_ * believed_.wheels.front().max_torque_Nm;
  return arm_m * f_d_ <= limit ? f_d_ : std::max(limit / arm_m, 3 * threshold_);
}

PoseTrack CaptureController::measuredEe() const {
  PoseTrack m;
  m.x = z_.tail(3);
  m.v = z_dot_.tail(3);
  return m;
}

// The goal each phase moves to: the stand-off on the fixture's normal, or the park clear of the target's swept circle
// on the line to the shoulder.
PoseTrack CaptureController::goalFor(CapturePhase phase, const ports::SensorReadings& r) const {
  if (phase == CapturePhase::Waiting) {
    // On the ray from the shoulder to the target's CoM, pointing along it, the clearance outside the target's swept
    // circle, moved along the ray into the arm's reach where the target is too far or too near for that.
    const Eigen::Vector2d c(r.target_position_m[0], r.target_position_m[1]), s = reach_.shoulder(r);
    const double dist = (c - s).norm();
    const Eigen::Vector2d u = (c - s) / dist;
    const double wanted = dist - (target_radius_m_ + rv_.park_clearance_m), rho = reach_.clampRadial(wanted);
    PoseTrack g;
    g.x << s + rho * u, std::atan2(u.y(), u.x());
    // The park moves with the target's drift along the ray, not across it (the base's own motion is slow).
    const Eigen::Vector2d v_t(r.target_velocity_mps[0], r.target_velocity_mps[1]);
    g.v << (rho == wanted ? v_t.dot(u) : 0.0) * u, 0.0;
    return g;
  }
  return fixture_.at(r).standOff(rv_.standoff_m);
}

// The fixture and its stand-off within the arm's reach at every sampled horizon of [from_s, to_s] (constant target
// velocity and rate; the base where it is now).
// The base where it will be with the EE at ee_p: the system's CoM does not move (no external force before the touch,
// thrusters off), so moving the EE by Δ moves the base by −κ Δ, κ = Σ mᵢ sᵢ / M with sᵢ the fraction of the arm's
// length at link i's CoM: each link's CoM taken to move with that fraction of the EE's motion (a rotation about the
// shoulder). Table I: κ = 0.057, so the 0.6 m of the approach recoils the base by ~3.5 cm, as much as the reach
// margin.
Eigen::Vector2d CaptureController::recoil(const Eigen::Vector2d& ee_p) const {
  return -recoil_ratio_ * (ee_p - z_.segment<2>(1));
}

bool CaptureController::reachableOver(const ports::SensorReadings& r, double from_s, double to_s,
                                      double extra_margin_m) const {
  constexpr int kSamples = 5;
  for (int k = 0; k < kSamples; ++k) {
    const double h = from_s + (to_s - from_s) * k / (kSamples - 1);
    const FixtureState f = fixture_.at(r, h);
    const PoseTrack s = f.standOff(rv_.standoff_m);
    if (reach_.margin(r, f.p, f.ee_angle_rad, recoil(f.p)) < extra_margin_m ||
        reach_.margin(r, s.x.head<2>(), s.x.z(), recoil(s.x.head<2>())) < extra_margin_m)
      return false;
  }
  return true;
}

bool CaptureController::reachableAhead(const ports::SensorReadings& r, CapturePhase phase) const {
  const double H = rv_.reach_horizon_s;
  switch (phase) {
    case CapturePhase::Approach: {
      const double left = std::max(0.0, blend_.endTime() - r.t_s);
      return reachableOver(r, left, left + H, -kReachHysteresis_m);
    }
    case CapturePhase::StandOff: return reachableOver(r, 0, H, -kReachHysteresis_m);
    case CapturePhase::FinalApproach: return reachableOver(r, 0, 0, -kReachHysteresis_m);
    case CapturePhase::Waiting: {  // leave the park for a fixture in reach now and on arrival: a straight motion to a
                                   // stand-off still coming round would cross the path of the target's corners
      const PoseTrack s = fixture_.at(r).standOff(rv_.standoff_m);
      return reach_.margin(r, s.x.head<2>(), s.x.z()) >= 0 && approachDuration(r) > 0;
    }
    default: return true;
  }
}

// The wheel's share of Q_contr = M̄* u + c̄* (eq. 51's allocation, A x = Q_contr) per unit EE acceleration: column k
// of M̄* allocated, its wheel entry. Linear in u, so the attitude's hold (u_θb = 0) under an EE acceleration a asks
// the wheel for s·a, plus the velocity terms (c̄*), small at the approach's speeds (the margin of wheel_authority).
Eigen::Vector3d CaptureController::wheelSensitivity() const {
  Eigen::Vector3d s;
  for (int k = 0; k < 3; ++k) {
    wheel_rhs_ = data_.M_bar_star.col(1 + k);
    wheel_alloc_.solve(data_.Jc_bar_star_T, wheel_rhs_, wheel_x_);
    s(k) = wheel_x_(0);
  }
  return s;
}

// The peak wheel torque along an approach over duration_s from the EE as measured to the stand-off: the blend's
// acceleration (the goal's own plus the quintic offset's) sampled at 21 instants, through the sensitivity at the
// state now (the arm's configuration changes along the approach; measured against the drives in the tests).
double CaptureController::approachWheelTorque(const ports::SensorReadings& r, const Eigen::Vector3d& sensitivity,
                                              double duration_s) const {
  const PoseTrack goal = goalFor(CapturePhase::Approach, r);
  MovingGoalBlend b;
  b.start(r.t_s, measuredEe(), goal, duration_s);
  constexpr int kSamples = 21;
  double peak = 0;
  for (int k = 0; k < kSamples; ++k) {
    const PoseTrack ref = b.reference(r.t_s + duration_s * k / (kSamples - 1), goal);
    peak = std::max(peak, std::fabs(sensitivity.dot(ref.a)));
  }
  return peak;
}

// The approach's duration: trajectory.duration_s, shortened in 0.5 s steps until the fixture is in reach from the
// arrival on for reach_horizon_s; 0 when no such duration exists. Never below rendezvous.min_approach_s, and with the
// actuator limits never so short that the attitude's hold would ask the wheel for more than wheel_authority of its
// torque limit (the demand grows as 1/T²).
double CaptureController::approachDuration(const ports::SensorReadings& r, double* wheel_torque_Nm) const {
  const bool limited = believed_.actuators.limits && !believed_.wheels.empty();
  const double wheel_max = limited ? rob_authority_ * believed_.wheels.front().max_torque_Nm : 0;
  for (double T = path_.duration_s; T >= rv_.min_approach_s - 1e-9; T -= 0.5) {
    if (!reachableOver(r, T, T + rv_.reach_horizon_s, kReachHysteresis_m)) continue;
    // The longest duration in reach; the wheel's demand only grows as T shortens, so if this one asks too much, every
    // shorter one does (and the reach is checked first: it is the cheaper test, and while the fixture is out of reach
    // the park asks every tick).
    const double wheel = limited ? approachWheelTorque(r, wheelSensitivity(), T) : 0;
    if (wheel > wheel_max) return 0;
    if (wheel_torque_Nm != nullptr) *wheel_torque_Nm = wheel;
    return T;
  }
  return 0;
}

// Starts the approach over the duration approachDuration sizes (fallback_s when none fits; with fallback_s = 0 the
// current plan is kept), and records the plan.
void CaptureController::startApproach(const ports::SensorReadings& r, double fallback_s) {
  double wheel = 0;
  const double T = approachDuration(r, &wheel);
  if (T <= 0 && fallback_s <= 0) return;
  const double duration = T > 0 ? T : fallback_s;
  blend_.start(r.t_s, measuredEe(), goalFor(CapturePhase::Approach, r), duration);
  targets_.approach_duration_s = duration;
  targets_.approach_wheel_torque_Nm =
      T > 0 || !believed_.actuators.limits || believed_.wheels.empty()
          ? wheel
          : approachWheelTorque(r, wheelSensitivity(), duration);
}

bool CaptureController::settledOnStandOff(const ports::SensorReadings& r) const {
  const PoseTrack g = fixture_.at(r).standOff(rv_.standoff_m);
  const Eigen::Vector2d e(z_(1) - g.x(0), z_(2) - g.x(1));
  const Eigen::Vector2d edot(z_dot_(1) - g.v(0), z_dot_(2) - g.v(1));
  const double e_theta = std::remainder(z_(3) - g.x(2), 2 * M_PI);
  return e.norm() < rv_.settle_position_m && edot.norm() < rv_.settle_speed_mps &&
         std::fabs(e_theta) < rv_.settle_angle_rad;
}

// Re-plans on entering a phase: every free-space motion starts from the EE as measured (pose and velocity), so the
// reference is continuous with the motion whatever the law ran before.
void CaptureController::enterPhase(CapturePhase phase, const ports::SensorReadings& r) {
  switch (phase) {
    case CapturePhase::Approach:  // from the park: as long as the fixture allows
      startApproach(r, rv_.min_approach_s);
      break;
    case CapturePhase::BackOff:  // a short way back from the face
      blend_.start(r.t_s, measuredEe(), goalFor(phase, r), rv_.replan_s);
      force_integral_ = 0;
      break;
    case CapturePhase::Waiting:  // across the workspace: at the path's pace
      blend_.start(r.t_s, measuredEe(), goalFor(phase, r), path_.duration_s);
      force_integral_ = 0;
      break;
    case CapturePhase::FinalApproach:
      have_prev_force_ = false;
      force_integral_ = 0;
      break;
    case CapturePhase::Captured:
    case CapturePhase::Missed:
      phase_ = phase == CapturePhase::Missed ? Missed : Grasping;
      startStabilisation(r);
      break;
    default:
      break;
  }
}

// The free-space law on a moving reference: eqs. 58–60's PD about x_d with ẍ_d fed forward, the attitude as eqs. 53–54.
void CaptureController::trackLaw(const PoseTrack& ref) {
  have_prev_force_ = false;
  x_d_ = ref.x;
  x_d_(2) = z_(3) + std::remainder(x_d_(2) - z_(3), 2 * M_PI);
  e_(0) = std::remainder(z_(0) - theta_b_d_, 2 * M_PI);
  e_.tail(3) = z_.tail(3) - x_d_;
  u_(0) = -attitude_.k_d * z_dot_(0) - attitude_.k_p * e_(0);
  for (int i = 0; i < 3; ++i) {
    const double edot = z_dot_(1 + i) - ref.v(i);
    u_(1 + i) = ref.a(i) + (-free_.k_d * edot - free_.k_p * e_(1 + i)) / free_.m_d;
  }
  q_contr_.noalias() = data_.M_bar_star * u_;
  q_contr_ += data_.c_bar_star;
}

void CaptureController::writeCommand(const ports::SensorReadings& r, bool spacecraft_tick,
                                     ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  allocate(data_, spacecraft_tick);
  if (commandUnsafe()) {  // near a singularity the reduced dynamics ask for unbounded torques: abort, the safe hold
    sup_.abort(r.t_s, "a commanded torque beyond its safety bound");
    targets_.phase = static_cast<int>(sup_.phase());
    targets_.outcome = outcomeName(sup_.outcome());
    targets_.outcome_reason = sup_.reason();
    safeHold(r, out);
    return;
  }
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = alloc_.qC()[w];
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = alloc_.qC()[nw + j];
  targets_.base_angle_rad = theta_b_d_;
  for (int i = 0; i < 3; ++i) {
    targets_.ee_pose[static_cast<std::size_t>(i)] = x_d_(i);
    targets_.ee_error[static_cast<std::size_t>(i)] = e_(1 + i);
  }
}

// Aborted: the safe hold, which needs no Cartesian model (an abort may come near a singularity, where the reduced
// dynamics' J_e⁻¹ is ill-conditioned): each joint damped, −D q̇ with D = 2ζω_n I_j (the link's own inertia about its
// joint, the attitude gains' ω_n and ζ), and the base attitude held by the wheel alone, τ_rw = I_z (k_p e + k_d θ̇_b)
// with I_z the system's rotational inertia at the measured state (M_q's base-rotation entry: the wheel's torque
// reacts on the base as −τ_rw).
void CaptureController::safeHold(const ports::SensorReadings& r, ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  const double I_z = data_.M_q(2, 2);
  const double e = std::remainder(z_(0) - theta_b_d_, 2 * M_PI);
  for (int w = 0; w < nw; ++w)
    out.wheel_torque_Nm[static_cast<std::size_t>(w)] =
        w == 0 ? I_z * (attitude_.k_p * e + attitude_.k_d * r.base_rate_radps) : 0.0;
  for (int j = 0; j < nj; ++j) {
    const auto& l = believed_.arm.links[static_cast<std::size_t>(j)];
    const double I_j = l.inertia_kgm2 + l.mass_kg * l.joint_to_com_m * l.joint_to_com_m;
    out.joint_torque_Nm[static_cast<std::size_t>(j)] =
        -attitude_.k_d * I_j * r.joint_rate_radps[static_cast<std::size_t>(j)];
  }
  out.gripper_close = false;
  targets_.contact_weight = 0;
  targets_.desired_force_N = 0;
}

// Rigidised: the brakes hold the joints, so the stack is one body with the wheel. Its attitude is held by the wheel
// alone on the spacecraft ticks (held between): with the joints locked, M_bb v̇_b = [0, 0, 0, τ_rw] − c_b over
// v_b = [v_x, v_y, ω, q̇_rw] (the stack's model, M_q's leading block), so ω̇ = (M_bb⁻¹)(ω, rw) τ_rw + (M_bb⁻¹ (−c_b))(ω),
// and τ_rw gives eqs. 53–54's ω̇_d = −k_d ω − k_p e exactly. The joint motors are off: the brakes hold.
void CaptureController::lockedHold(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints(), nb = 3 + nw;
  if (spacecraft_tick && nw > 0) {
    model::computeDynamics(*stack_, *stack_data_, state_);
    mbb_ = stack_data_->M_q.topLeftCorner(nb, nb);
    mbb_ldlt_.compute(mbb_);
    unit_rw_.setZero();
    unit_rw_(3) = 1;
    const double gain = mbb_ldlt_.solve(unit_rw_)(2);
    const double drift = -mbb_ldlt_.solve(stack_data_->c_q.head(nb))(2);
    const double e = std::remainder(r.base_angle_rad - theta_b_d_, 2 * M_PI);
    const double wdot_d = -attitude_.k_d * r.base_rate_radps - attitude_.k_p * e;
    locked_tau_rw_ = (wdot_d - drift) / gain;
  }
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = w == 0 ? locked_tau_rw_ : 0.0;
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = 0.0;
  out.gripper_close = true;
  out.brake_joints = true;
  targets_.contact_weight = 0;
  targets_.desired_force_N = 0;
}

void CaptureController::rendezvousTick(const ports::SensorReadings& r, bool spacecraft_tick,
                                       ports::ActuatorCommand& out) {
  if (!blend_started_) {  // the first tick: the approach, as long as the fixture allows
    blend_started_ = true;
    startApproach(r, path_.duration_s);
  }
  // The approach once more when the target's estimate has converged (five time constants of its 10 rad/s filters):
  // the first tick's plan used the target's rate before the filters had seen it move.
  if (!replanned_ && r.t_s >= path_.start_s + kEstimateSettle_s && sup_.phase() == CapturePhase::Approach) {
    replanned_ = true;
    startApproach(r, 0);  // only where a duration fits now; else the first tick's plan goes on
  }
  // Touch detection, as in the path mode, and a collision anywhere (a force held above the threshold).
  force_ << r.contact_force_W_N[0], r.contact_force_W_N[1], 0.0;
  const double gap = fixture_.gap(r);
  const bool over = r.contact_force_N > threshold_;
  over_threshold_ticks_ = over ? over_threshold_ticks_ + 1 : 0;
  // Two ticks in a row: a single sample of the two-axis noise exceeds 5σ once in 2.7e5 (Rayleigh), about once in a
  // hundred 2 s final approaches (measured: one false touch in the 100-run campaign, which then met the face at speed);
  // two in a row once in 7e10. A true touch is seen 1 ms later.
  const bool touching_now = over && over_threshold_ticks_ >= 2 && gap < gap_m_;
  if (!touching_now) force_.setZero();
  const bool in_contact = latchTouch(r, touching_now);
  const CapturePhase before = sup_.phase();
  const double v_glide = glideSpeed(gap, rv_.glide_rate_per_s, v_app_, rv_.glide_max_speed_mps);
  const SupervisorInputs in = supervisorInputs(r, before, touching_now, in_contact, v_glide);
  const CapturePhase phase = sup_.update(in);
  if (sup_.entered()) enterPhase(phase, r);

  targets_.phase = static_cast<int>(phase);
  targets_.outcome = outcomeName(sup_.outcome());
  targets_.outcome_reason = sup_.reason();
  targets_.attempts = sup_.attempts();
  targets_.faults = sup_.faults();
  switch (phase) {
    case CapturePhase::Captured:
    case CapturePhase::Missed:
      stabilise(r, spacecraft_tick, out);
      out.brake_joints = sup_.brakesCommanded();
      return;
    case CapturePhase::Rigidised:
      lockedHold(r, spacecraft_tick, out);
      return;
    case CapturePhase::FinalApproach:
    case CapturePhase::Contact:
    case CapturePhase::Grasping:
      contactLaw(r, in_contact, v_glide, fixture_.at(r).a);
      targets_.contact_weight = 1;
      targets_.desired_force_N = f_ref_;  // the force the law asked for this tick (wheel authority, ramp)
      break;
    case CapturePhase::Aborted:
      safeHold(r, out);
      return;
    default:
      trackLaw(blend_.reference(r.t_s, goalFor(phase, r)));
      targets_.contact_weight = 0;
      targets_.desired_force_N = 0;
      break;
  }
  out.gripper_close = phase == CapturePhase::Grasping;
  writeCommand(r, spacecraft_tick, out);
}


SupervisorInputs CaptureController::supervisorInputs(const ports::SensorReadings& r, CapturePhase before,
                                                     bool touching_now, bool in_contact, double v_glide) {
  SupervisorInputs in;
  in.t_s = r.t_s;
  in.touching = touching_now || over_threshold_ticks_ >= kCollisionTicks;
  in.in_contact = in_contact;
  in.contact_lost = r.contact_lost;
  in.motion_done = blend_.done(r.t_s);
  in.settled = settledOnStandOff(r);
  in.reachable_ahead = reachableAhead(r, before);
  in.reference_out_of_reach = referenceOutOfReach(r, before);
  in.closing_too_fast = before == CapturePhase::FinalApproach && normal_speed_ > v_glide + sv_.closing_margin_mps;
  in.grasp_ok = in_contact && r.t_s - streak_start_s_ >= capture_.window_s &&
                std::fabs(normal_speed_) < capture_.max_normal_speed_mps &&
                std::fabs(tangential_offset_) < capture_.max_tangential_offset_m;
  in.saturated = r.actuator_saturated;
  double max_rate = 0;
  for (double w : r.joint_rate_radps) max_rate = std::max(max_rate, std::fabs(w));
  in.unsafe = max_rate > sv_.max_joint_rate_radps;
  in.holding = r.gripper_holding;
  in.missed = r.gripper_missed;
  in.brakes_engaged = r.brakes_engaged;
  if (before == CapturePhase::Captured) in.rigid_ok = rigidOk(r);  // the target at rest on the EE: brake the arm
  return in;
}

// The motion's goal (or in contact the fixture), against the arm's reach for the base where it is: the base recoils
// from every push (thrusters off), so a goal that moves with the target can leave the reach while the EE follows
// it, stretching the arm to its singularity.
bool CaptureController::referenceOutOfReach(const ports::SensorReadings& r, CapturePhase before) {
  Eigen::Vector2d p;
  double angle = 0;
  if (before == CapturePhase::FinalApproach || before == CapturePhase::Contact || before == CapturePhase::Grasping) {
    const FixtureState f = fixture_.at(r);
    p = f.p;
    angle = f.ee_angle_rad;
  } else {  // the goal the motion ends on (the reference starts from the EE, wherever it is)
    const PoseTrack goal = goalFor(before, r);
    p = goal.x.head<2>();
    angle = goal.x.z();
  }
  return reach_.margin(r, p, angle) < -kReachHysteresis_m;
}

// The target at rest on the EE relative to the base.
bool CaptureController::rigidOk(const ports::SensorReadings& r) const {
  const Eigen::Vector2d p_b(r.base_position_m[0], r.base_position_m[1]);
  const Eigen::Vector2d rel = z_.segment<2>(1) - p_b;
  const Eigen::Vector2d v_rel = z_dot_.segment<2>(1) - Eigen::Vector2d(r.base_velocity_mps[0], r.base_velocity_mps[1]) -
                                r.base_rate_radps * Eigen::Vector2d(-rel.y(), rel.x());
  return v_rel.norm() < rv_.rigidise_speed_mps && std::fabs(z_dot_(3) - r.base_rate_radps) < rv_.rigidise_rate_radps;
}

}  // namespace ccsim::control
