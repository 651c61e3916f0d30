#include "ccsim/estimation/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/payload.hpp"

namespace ccsim::estimation {
namespace {

constexpr double kMinArmRcond = 1e-3;

double variance(bool noisy, double sigma) { return measurementVariance(noisy, sigma); }

}  // namespace

Estimator::Estimator(const scenario::Scenario& s)
    : model_(model::Model::build(model::describe(model::believedSystem(s)))),
      data_(model_),
      dt_s_(1.0 / s.controller.manipulator_rate_hz) {
  if (model_.dimension() != model::Dimension::Planar)
    throw std::invalid_argument("controller.estimator: kalman is wired for planar systems");
  const scenario::System believed = model::believedSystem(s);
  target_mass_kg_ = believed.target.mass_kg;
  target_inertia_kgm2_ = believed.target.inertia_kgm2;
  contact_point_T_ = Eigen::Vector2d(believed.target.contact_point_m[0], believed.target.contact_point_m[1]);

  const auto& se = s.sensors;
  const bool noisy = se.noise;
  const double sc_dt = 1.0 / s.controller.spacecraft_rate_hz;
  r_pos_ = variance(noisy, se.camera_position_sigma_m);
  r_ee_angle_ = r_target_angle_ = variance(noisy, se.camera_angle_sigma_rad);
  // The attitude is the gyro's rate integrated from a known start: its error is the angle random walk and the
  // bias's drift over the run, ~1e-3 deg (1.7e-5 rad) in 30 s (docs/sensors.md); 1e-5 rad is that order for the
  // capture runs' 20 s.
  r_attitude_ = variance(noisy, 1e-5);
  const double su = se.gyro.bias_walk_radps_per_sqrt_s, sv = se.gyro.rate_noise_radps_sqrt_s;
  r_gyro_ = variance(noisy, std::sqrt(sv * sv / sc_dt + su * su * sc_dt / 12.0 +
                                      se.gyro.initial_bias_radps * se.gyro.initial_bias_radps));
  // Wheel rates: eq. 77's first-difference variance of the encoder counts.
  const double dT = se.velocity_difference_period_s, q = se.encoder_resolution_rad;
  r_wheel_ = variance(noisy, std::sqrt(2.0 / (dT * dT) * q * q / 12.0));

  const auto& e = s.controller.estimator;
  q_base_ = AxisFilter::noiseForBandwidth(e.base_bandwidth_radps, r_pos_, dt_s_);
  q_attitude_ = AxisFilter::noiseForBandwidth(e.base_bandwidth_radps, r_attitude_, sc_dt);
  q_ee_ = AxisFilter::noiseForBandwidth(e.ee_bandwidth_radps, r_pos_, dt_s_);
  q_ee_angle_ = AxisFilter::noiseForBandwidth(e.ee_bandwidth_radps, r_ee_angle_, dt_s_);
  // The EE's accelerations carry the model's persistent errors (±10 % masses under the contact push): a bias state.
  qd_ee_ = AxisFilter::biasNoiseForBandwidth(e.bias_bandwidth_radps, r_pos_, dt_s_);
  qd_ee_angle_ = AxisFilter::biasNoiseForBandwidth(e.bias_bandwidth_radps, r_ee_angle_, dt_s_);
  q_target_ = AxisFilter::noiseForBandwidth(e.target_bandwidth_radps, r_pos_, dt_s_);
  q_target_angle_ = AxisFilter::noiseForBandwidth(e.target_bandwidth_radps, r_target_angle_, dt_s_);
  // A rate measured directly: bandwidth ω of a random-walk filter needs q = ω² r T.
  q_wheel_ = e.wheel_bandwidth_radps * e.wheel_bandwidth_radps * r_wheel_ * dt_s_;

  const int nv = model_.nv(), nw = model_.nWheels(), nj = model_.nJoints(), nt = model_.nTask();
  if (nj != nt) throw std::invalid_argument("controller.estimator: kalman needs as many joints as task coordinates");
  wheels_.resize(static_cast<std::size_t>(nw));
  state_.q_rw.setZero(nw);
  state_.qd_rw.setZero(nw);
  state_.q.setZero(nj);
  state_.qd.setZero(nj);
  v_q_.setZero(nv);
  rhs_.setZero(nv);
  a_q_.setZero(nv);
  a_e_.setZero(nt);
  v_arm_rhs_.setZero(nt);
  q_dot_.setZero(nj);
  f_on_ee_.setZero();
  ldlt_ = Eigen::LDLT<Eigen::MatrixXd>(nv);
  arm_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nj);
  J_arm_.setZero(nt, nj);
  prev_.wheel_rate_radps.assign(static_cast<std::size_t>(nw), 0.0);
  prev_.joint_angle_rad.assign(static_cast<std::size_t>(nj), 0.0);
  prev_.joint_rate_radps.assign(static_cast<std::size_t>(nj), 0.0);
}

// The model's state at the previous estimate, its dynamics, and the accelerations over the interval just ended:
// M_q v̇_q = [0, τ_rw, τ] − c_q + J_eᵀ F_on_EE (F_on_EE = −F_ext, the measured force on the target), a_e = J_e v̇_q + J̇_e v_q.
void Estimator::predictAccelerations(const ports::SensorReadings& r, const ports::ActuatorCommand& applied) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  state_.setPlanar(r.base_position_m[0], r.base_position_m[1], r.base_angle_rad, r.base_velocity_mps[0],
                   r.base_velocity_mps[1], r.base_rate_radps, r.wheel_rate_radps, r.joint_angle_rad, r.joint_rate_radps);
  model::computeDynamics(model_, data_, state_);
  v_q_ << r.base_velocity_mps[0], r.base_velocity_mps[1], r.base_rate_radps, state_.qd_rw, state_.qd;
  rhs_.setZero();
  const bool commanded = applied.wheel_torque_Nm.size() == static_cast<std::size_t>(nw) &&
                         applied.joint_torque_Nm.size() == static_cast<std::size_t>(nj);
  if (commanded) {
    for (int w = 0; w < nw; ++w) rhs_[3 + w] = applied.wheel_torque_Nm[static_cast<std::size_t>(w)];
    for (int j = 0; j < nj; ++j) rhs_[3 + nw + j] = applied.joint_torque_Nm[static_cast<std::size_t>(j)];
  }
  rhs_ -= data_.c_q;
  // Once the gripper holds, the tip's contact with the face is internal to the stack: no external force.
  if (holding_)
    f_on_ee_.setZero();
  else
    f_on_ee_ << -r.contact_force_W_N[0], -r.contact_force_W_N[1], 0.0;
  rhs_.noalias() += data_.J_e.transpose() * f_on_ee_;
  ldlt_.compute(data_.M_q);
  a_q_ = ldlt_.solve(rhs_);
  a_e_ = data_.Jdot_e_v;
  a_e_.noalias() += data_.J_e * a_q_;
}

void Estimator::start(const ports::SensorReadings& in) {
  prev_ = in;
  predictAccelerations(in, ports::ActuatorCommand{});  // J_e at the first readings, for the EE's initial velocity
  const Eigen::Vector3d v_e = data_.J_e * v_q_;
  const double r_v = r_wheel_;  // the readings' rates carry eq. 77's variance
  base_x_.init(in.base_position_m[0], in.base_velocity_mps[0], r_pos_, r_v, q_base_);
  base_y_.init(in.base_position_m[1], in.base_velocity_mps[1], r_pos_, r_v, q_base_);
  base_theta_.init(in.base_angle_rad, in.base_rate_radps, r_attitude_, r_gyro_, q_attitude_, 0, true);
  ee_x_.init(in.ee_position_m[0], v_e[0], r_pos_, r_v, q_ee_, qd_ee_);
  ee_y_.init(in.ee_position_m[1], v_e[1], r_pos_, r_v, q_ee_, qd_ee_);
  ee_theta_.init(in.ee_angle_rad, v_e[2], r_ee_angle_, r_v, q_ee_angle_, qd_ee_angle_, true);
  target_x_.init(in.target_position_m[0], in.target_velocity_mps[0], r_pos_, r_v, q_target_);
  target_y_.init(in.target_position_m[1], in.target_velocity_mps[1], r_pos_, r_v, q_target_);
  target_theta_.init(in.target_angle_rad, in.target_rate_radps, r_target_angle_, r_v, q_target_angle_, 0, true);
  for (std::size_t w = 0; w < wheels_.size(); ++w) wheels_[w].init(0, in.wheel_rate_radps[w], 0, r_wheel_, q_wheel_);
  started_ = true;
}

void Estimator::update(const ports::SensorReadings& in, const ports::ActuatorCommand& applied, bool spacecraft_tick,
                       ports::SensorReadings& out) {
  if (in.joint_angle_rad.size() != prev_.joint_angle_rad.size() || in.wheel_rate_radps.size() != wheels_.size())
    throw std::invalid_argument("estimator: readings have the wrong number of joints or wheels");
  out = in;  // joint angles (encoders), contact force and gripper switches pass through
  if (!started_) {
    start(in);
  } else {
    if (in.gripper_holding && !holding_) holdTarget();
    predict(applied);
    measure(in, spacecraft_tick);
  }
  writeEstimate(in, out);
  writeJointRates(in, out);
  prev_ = out;
}

// The gripper's switch says the target now rides on the last link: from here on the model is the stack's (the target
// as believed, where the filter last saw it), and the target moves with the EE.
void Estimator::holdTarget() {
  holding_ = true;
  model_ = model::Model::build(model::withPayload(
      model_, data_, Eigen::Vector3d(prev_.target_position_m[0], prev_.target_position_m[1], 0), target_mass_kg_,
      target_inertia_kgm2_));
  data_ = model::Data(model_);
}

// Predict over the interval just ended with the model's accelerations at the previous estimate.
void Estimator::predict(const ports::ActuatorCommand& applied) {
  predictAccelerations(prev_, applied);
  const double T = dt_s_;
  base_x_.predict(a_q_[0], T);
  base_y_.predict(a_q_[1], T);
  base_theta_.predict(a_q_[2], T);
  for (std::size_t w = 0; w < wheels_.size(); ++w) wheels_[w].predict(a_q_[3 + static_cast<Eigen::Index>(w)], T);
  ee_x_.predict(a_e_[0], T);
  ee_y_.predict(a_e_[1], T);
  ee_theta_.predict(a_e_[2], T);
  // The free target under the measured push: a = F / m_t, α = (r × F) / I_t about its CoM.
  const double ct = std::cos(prev_.target_angle_rad), st = std::sin(prev_.target_angle_rad);
  const Eigen::Vector2d r_c(ct * contact_point_T_.x() - st * contact_point_T_.y(),
                            st * contact_point_T_.x() + ct * contact_point_T_.y());
  const double fx = prev_.contact_force_W_N[0], fy = prev_.contact_force_W_N[1];
  if (!holding_) {
    target_x_.predict(fx / target_mass_kg_, T);
    target_y_.predict(fy / target_mass_kg_, T);
    target_theta_.predict((r_c.x() * fy - r_c.y() * fx) / target_inertia_kgm2_, T);
  } else {  // held: it moves with the EE
    target_x_.predict(a_e_[0], T);
    target_y_.predict(a_e_[1], T);
    target_theta_.predict(a_e_[2], T);
  }
}

// Measurements: cameras every tick; attitude and gyro when the spacecraft loop sampled them.
void Estimator::measure(const ports::SensorReadings& in, bool spacecraft_tick) {
  base_x_.measurePosition(in.base_position_m[0], r_pos_);
  base_y_.measurePosition(in.base_position_m[1], r_pos_);
  if (spacecraft_tick) {
    base_theta_.measurePosition(in.base_angle_rad, r_attitude_);
    base_theta_.measureVelocity(in.base_rate_radps, r_gyro_);
  }
  for (std::size_t w = 0; w < wheels_.size(); ++w) wheels_[w].measureVelocity(in.wheel_rate_radps[w], r_wheel_);
  ee_x_.measurePosition(in.ee_position_m[0], r_pos_);
  ee_y_.measurePosition(in.ee_position_m[1], r_pos_);
  ee_theta_.measurePosition(in.ee_angle_rad, r_ee_angle_);
  target_x_.measurePosition(in.target_position_m[0], r_pos_);
  target_y_.measurePosition(in.target_position_m[1], r_pos_);
  target_theta_.measurePosition(in.target_angle_rad, r_target_angle_);
}

// The filters' states into the readings, and the target's acceleration under the measured push (or the EE's, held).
void Estimator::writeEstimate(const ports::SensorReadings& in, ports::SensorReadings& out) const {
  out.base_position_m = {base_x_.p(), base_y_.p()};
  out.base_angle_rad = base_theta_.p();
  out.base_velocity_mps = {base_x_.v(), base_y_.v()};
  out.base_rate_radps = base_theta_.v();
  for (std::size_t w = 0; w < wheels_.size(); ++w) out.wheel_rate_radps[w] = wheels_[w].v();
  out.ee_position_m = {ee_x_.p(), ee_y_.p()};
  out.ee_angle_rad = ee_theta_.p();
  out.target_position_m = {target_x_.p(), target_y_.p()};
  out.target_angle_rad = target_theta_.p();
  out.target_velocity_mps = {target_x_.v(), target_y_.v()};
  out.target_rate_radps = target_theta_.v();
  out.target_acceleration_mps2 = {in.contact_force_W_N[0] / target_mass_kg_, in.contact_force_W_N[1] / target_mass_kg_};
  if (holding_) {
    out.target_acceleration_mps2 = {a_e_[0], a_e_[1]};
    out.target_angular_acceleration_radps2 = a_e_[2];
  } else {
    const double ct = std::cos(out.target_angle_rad), st = std::sin(out.target_angle_rad);
    const double rx = ct * contact_point_T_.x() - st * contact_point_T_.y();
    const double ry = st * contact_point_T_.x() + ct * contact_point_T_.y();
    out.target_angular_acceleration_radps2 =
        (rx * in.contact_force_W_N[1] - ry * in.contact_force_W_N[0]) / target_inertia_kgm2_;
  }
}

// Joint rates from the filtered EE and base velocities: J_arm q̇ = v_e − J_base v_b − J_wheel q̇_rw (J_e at the
// previous estimate's configuration, 1 ms old).
void Estimator::writeJointRates(const ports::SensorReadings& in, ports::SensorReadings& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  v_arm_rhs_ << ee_x_.v(), ee_y_.v(), ee_theta_.v();
  const Eigen::Vector3d v_b(base_x_.v(), base_y_.v(), base_theta_.v());
  v_arm_rhs_.noalias() -= data_.J_e.leftCols(3) * v_b;
  for (int w = 0; w < nw; ++w) v_arm_rhs_ -= data_.J_e.col(3 + w) * wheels_[static_cast<std::size_t>(w)].v();
  J_arm_ = data_.J_e.rightCols(nj);
  arm_lu_.compute(J_arm_);
  // Near a singularity of the arm (an outstretched or folded elbow) J_arm⁻¹ turns the filters' noise into unbounded
  // rates, and at it into NaN: there the encoders' rates (eq. 77) serve instead. Below 1e-3 of reciprocal condition
  // the Jacobian's amplification exceeds 1e3 (1-norm; the elbow within ~1.5° of straight); the capture's poses stay
  // above 0.04 (robust_nonideal 0.044, moving_nonideal 0.042, measured from their joint angles).
  if (!(arm_lu_.rcond() >= kMinArmRcond)) {  // NaN at an exactly singular J_arm
    for (int j = 0; j < nj; ++j) out.joint_rate_radps[static_cast<std::size_t>(j)] = in.joint_rate_radps[static_cast<std::size_t>(j)];
  } else {
    q_dot_ = arm_lu_.solve(v_arm_rhs_);
    for (int j = 0; j < nj; ++j) out.joint_rate_radps[static_cast<std::size_t>(j)] = q_dot_[j];
  }
}

std::unique_ptr<Estimator> makeEstimator(const scenario::Scenario& s) {
  if (s.controller.estimator.type == "none") return nullptr;
  if (s.controller.estimator.type == "kalman") return std::make_unique<Estimator>(s);
  throw std::invalid_argument("unknown controller.estimator.type '" + s.controller.estimator.type + "'");
}

}  // namespace ccsim::estimation
