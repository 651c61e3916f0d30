#include "ccsim/estimation/spatial_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ccsim/model/arrays.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/payload.hpp"

namespace ccsim::estimation {

SpatialEstimator::SpatialEstimator(const scenario::Scenario& s)
    : model_(model::Model::build(model::describe(model::believedSystem(s)))),
      data_(model_),
      dt_s_(1.0 / s.controller.manipulator_rate_hz) {
  if (model_.dimension() != model::Dimension::Spatial)
    throw std::invalid_argument("spatial estimator: the system is not spatial");
  const scenario::System believed = model::believedSystem(s);
  target_mass_kg_ = believed.spatial.target.mass_kg;
  target_inertia_T_ = model::toTensor(believed.spatial.target.inertia_kgm2);  // target axes
  const auto& se = s.sensors;
  const double q = se.encoder_resolution_rad, dT = se.velocity_difference_period_s;
  r_pos_ = measurementVariance(se.noise, se.camera_position_sigma_m);
  r_encoder_ = measurementVariance(se.noise, q / std::sqrt(12.0));                        // quantisation, uniform
  r_wheel_ = measurementVariance(se.noise, std::sqrt(2.0 / (dT * dT) * q * q / 12.0));  // eq. 77
  const auto& e = s.controller.estimator;
  q_base_ = AxisFilter::noiseForBandwidth(e.base_bandwidth_radps, r_pos_, dt_s_);
  q_joint_ = AxisFilter::noiseForBandwidth(e.ee_bandwidth_radps, r_encoder_, dt_s_);
  qd_joint_ = AxisFilter::biasNoiseForBandwidth(e.bias_bandwidth_radps, r_encoder_, dt_s_);
  q_target_ = AxisFilter::noiseForBandwidth(e.target_bandwidth_radps, r_pos_, dt_s_);
  q_wheel_ = e.wheel_bandwidth_radps * e.wheel_bandwidth_radps * r_wheel_ * dt_s_;  // a rate measured directly
  if (believed.spatial.target.enabled) {
    const double r_angle = measurementVariance(se.noise, se.camera_angle_sigma_rad);
    const double r_rate = measurementVariance(se.noise, std::sqrt(2.0) / dT * se.camera_angle_sigma_rad);  // eq. 77
    target_attitude_.emplace(target_inertia_T_, r_angle, r_rate,
                             AxisFilter::noiseForBandwidth(e.target_bandwidth_radps, r_angle, dt_s_));
  }
  const int nv = model_.nv(), nw = model_.nWheels(), nj = model_.nJoints();
  joints_.resize(static_cast<std::size_t>(nj));
  wheels_.resize(static_cast<std::size_t>(nw));
  state_.q_rw.setZero(nw);
  state_.qd_rw.setZero(nw);
  state_.q.setZero(nj);
  state_.qd.setZero(nj);
  rhs_.setZero(nv);
  a_q_.setZero(nv);
  f_on_ee_.setZero(model_.nTask());
  ldlt_ = Eigen::LDLT<Eigen::MatrixXd>(nv);
  prev_.wheel_rate_radps.assign(static_cast<std::size_t>(nw), 0.0);
  prev_.joint_angle_rad.assign(static_cast<std::size_t>(nj), 0.0);
  prev_.joint_rate_radps.assign(static_cast<std::size_t>(nj), 0.0);
}

// The model at the previous estimate and its accelerations over the interval just ended:
// M_q v̇_q = [0, τ_rw, τ] − c_q + J_eᵀ [F_on_EE; 0] (F_on_EE = −F_ext, the measured force on the target).
void SpatialEstimator::predictAccelerations(const ports::SpatialSensorReadings& r, const ports::ActuatorCommand& applied) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  state_.setSpatial(r.base_position_m, r.base_orientation, r.base_velocity_mps, r.base_rate_B_radps, r.wheel_rate_radps,
                    r.joint_angle_rad, r.joint_rate_radps);
  model::computeDynamics(model_, data_, state_);
  rhs_.setZero();
  if (applied.wheel_torque_Nm.size() == static_cast<std::size_t>(nw) &&
      applied.joint_torque_Nm.size() == static_cast<std::size_t>(nj)) {
    for (int w = 0; w < nw; ++w) rhs_[6 + w] = applied.wheel_torque_Nm[static_cast<std::size_t>(w)];
    for (int j = 0; j < nj; ++j) rhs_[6 + nw + j] = applied.joint_torque_Nm[static_cast<std::size_t>(j)];
  }
  rhs_ -= data_.c_q;
  f_on_ee_.setZero();
  if (!r.gripper_holding)
    for (int a = 0; a < 3; ++a) f_on_ee_[a] = -r.contact_force_W_N[static_cast<std::size_t>(a)];
  rhs_.noalias() += data_.J_e.transpose() * f_on_ee_;
  ldlt_.compute(data_.M_q);
  a_q_ = ldlt_.solve(rhs_);
}

void SpatialEstimator::start(const ports::SpatialSensorReadings& in) {
  const double r_v = r_wheel_;  // the readings' rates carry eq. 77's variance
  for (int a = 0; a < 3; ++a) {
    base_[a].init(in.base_position_m[static_cast<std::size_t>(a)], in.base_velocity_mps[static_cast<std::size_t>(a)],
                  r_pos_, r_v, q_base_);
    target_[a].init(in.target_position_m[static_cast<std::size_t>(a)],
                    in.target_velocity_mps[static_cast<std::size_t>(a)], r_pos_, r_v, q_target_);
  }
  for (std::size_t j = 0; j < joints_.size(); ++j)
    joints_[j].init(in.joint_angle_rad[j], in.joint_rate_radps[j], r_encoder_, r_v, q_joint_, qd_joint_, true);
  if (target_attitude_ && in.has_target)
    target_attitude_->init(model::toQuaternion(in.target_orientation), model::toVector(in.target_angular_velocity_W_radps));
  for (std::size_t w = 0; w < wheels_.size(); ++w) wheels_[w].init(0, in.wheel_rate_radps[w], 0, r_wheel_, q_wheel_);
  started_ = true;
}

void SpatialEstimator::update(const ports::SpatialSensorReadings& in, const ports::ActuatorCommand& applied,
                              ports::SpatialSensorReadings& out) {
  if (in.joint_angle_rad.size() != joints_.size() || in.joint_rate_radps.size() != joints_.size() ||
      in.wheel_rate_radps.size() != wheels_.size())
    throw std::invalid_argument("spatial estimator: readings have the wrong number of joints or wheels");
  out = in;  // what passes through: attitude, gyro, the EE's orientation, force, switches
  if (!started_) {
    start(in);
  } else {
    if (in.gripper_holding && !holding_) holdTarget();
    predictAccelerations(prev_, applied);
    const double T = dt_s_;
    const int nw = static_cast<int>(wheels_.size());
    for (int a = 0; a < 3; ++a) {
      base_[a].predict(a_q_[a], T);
      base_[a].measurePosition(in.base_position_m[static_cast<std::size_t>(a)], r_pos_);
      // The free target under the measured push (prev_: the force over the interval); held, the camera alone.
      const double push = prev_.gripper_holding ? 0.0 : prev_.contact_force_W_N[static_cast<std::size_t>(a)] / target_mass_kg_;
      target_[a].predict(push, T);
      target_[a].measurePosition(in.target_position_m[static_cast<std::size_t>(a)], r_pos_);
    }
    if (target_attitude_ && in.has_target) {
      // The push's moment about the target's CoM over the interval, from the wrist's six-axis F/T: its moment about
      // the EE point carried to the CoM, M_E + (p_E − c_T) × F (the EE's pose from the camera, the CoM estimated);
      // held, a constant rate.
      const Eigen::Vector3d lever = model::toVector(prev_.ee_position_m) - model::toVector(prev_.target_position_m);
      const Eigen::Vector3d tau_W =
          prev_.gripper_holding ? Eigen::Vector3d::Zero()
                                : Eigen::Vector3d(model::toVector(prev_.contact_moment_W_Nm) + lever.cross(model::toVector(prev_.contact_force_W_N)));
      target_attitude_->predict(tau_W, T, !prev_.gripper_holding);
      target_attitude_->measure(model::toQuaternion(in.target_orientation), model::toVector(in.target_angular_velocity_W_radps));
    }
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      wheels_[w].predict(a_q_[6 + static_cast<Eigen::Index>(w)], T);
      wheels_[w].measureVelocity(in.wheel_rate_radps[w], r_wheel_);
    }
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      joints_[j].predict(a_q_[6 + nw + static_cast<Eigen::Index>(j)], T);
      joints_[j].measurePosition(in.joint_angle_rad[j], r_encoder_);
    }
  }
  for (int a = 0; a < 3; ++a) {
    out.base_position_m[static_cast<std::size_t>(a)] = base_[a].p();
    out.base_velocity_mps[static_cast<std::size_t>(a)] = base_[a].v();
    out.target_position_m[static_cast<std::size_t>(a)] = target_[a].p();
    out.target_velocity_mps[static_cast<std::size_t>(a)] = target_[a].v();
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    out.joint_angle_rad[j] = joints_[j].p();
    out.joint_rate_radps[j] = joints_[j].v();
  }
  for (std::size_t w = 0; w < wheels_.size(); ++w) out.wheel_rate_radps[w] = wheels_[w].v();
  if (target_attitude_ && in.has_target) {
    const Eigen::Quaterniond& q = target_attitude_->orientation();
    out.target_orientation = {q.w(), q.x(), q.y(), q.z()};
    const Eigen::Vector3d w = target_attitude_->angularVelocityW();
    out.target_angular_velocity_W_radps = {w.x(), w.y(), w.z()};
  }
  prev_ = out;
}

// From the first tick the fingers hold: the target is part of the last link in the model (at its estimated pose), so
// the predicted accelerations are the stack's (the planar estimator's holdTarget in 3-D). Once, at the grasp: the
// model and its workspace are rebuilt.
void SpatialEstimator::holdTarget() {
  holding_ = true;
  state_.setSpatial(prev_.base_position_m, prev_.base_orientation, prev_.base_velocity_mps, prev_.base_rate_B_radps,
                    prev_.wheel_rate_radps, prev_.joint_angle_rad, prev_.joint_rate_radps);
  model::forwardKinematics(model_, data_, state_);
  model_ = model::Model::build(model::withSpatialPayload(model_, data_, model::toVector(prev_.target_position_m),
                                                         model::toQuaternion(prev_.target_orientation).toRotationMatrix(),
                                                         target_mass_kg_, target_inertia_T_));
  data_ = model::Data(model_);
}

std::unique_ptr<SpatialEstimator> makeSpatialEstimator(const scenario::Scenario& s) {
  if (s.controller.estimator.type == "none") return nullptr;
  if (s.controller.estimator.type == "kalman") return std::make_unique<SpatialEstimator>(s);
  throw std::invalid_argument("unknown controller.estimator.type '" + s.controller.estimator.type + "'");
}

}  // namespace ccsim::estimation
