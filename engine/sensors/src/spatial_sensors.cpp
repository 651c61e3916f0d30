#include "ccsim/sensors/spatial_sensors.hpp"

#include <cmath>
#include <stdexcept>

namespace ccsim::sensors {

ports::Quat rotateBody(const ports::Quat& q, const ports::Vec3& theta) {
  const double angle = std::sqrt(theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2]);
  // Exp(θ) = [cos(|θ|/2), sin(|θ|/2) θ/|θ|]; its series below 1e-8 rad (sin x / x = 1 to round-off there).
  const double c = std::cos(0.5 * angle), s = angle > 1e-8 ? std::sin(0.5 * angle) / angle : 0.5;
  const double dw = c, dx = s * theta[0], dy = s * theta[1], dz = s * theta[2];
  ports::Quat r{q[0] * dw - q[1] * dx - q[2] * dy - q[3] * dz, q[0] * dx + q[1] * dw + q[2] * dz - q[3] * dy,
                q[0] * dy - q[1] * dz + q[2] * dw + q[3] * dx, q[0] * dz + q[1] * dy - q[2] * dx + q[3] * dw};
  const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (double& v : r) v /= n;
  return r;
}

ports::Vec3 bodyRate(const plant::SpatialPlantState& truth) {
  // v_B = q* ⊗ v_W ⊗ q, as R(q)ᵀ v_W.
  const auto& q = truth.base.orientation;
  const auto& w = truth.base_angular_velocity_W_radps;
  const double qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  const double r00 = 1 - 2 * (qy * qy + qz * qz), r01 = 2 * (qx * qy - qz * qw), r02 = 2 * (qx * qz + qy * qw);
  const double r10 = 2 * (qx * qy + qz * qw), r11 = 1 - 2 * (qx * qx + qz * qz), r12 = 2 * (qy * qz - qx * qw);
  const double r20 = 2 * (qx * qz - qy * qw), r21 = 2 * (qy * qz + qx * qw), r22 = 1 - 2 * (qx * qx + qy * qy);
  return {r00 * w[0] + r10 * w[1] + r20 * w[2], r01 * w[0] + r11 * w[1] + r21 * w[2],
          r02 * w[0] + r12 * w[1] + r22 * w[2]};
}

SpatialSensors::SpatialSensors(const scenario::Scenario& s)
    : cfg_(s.sensors),
      sc_dt_s_(1.0 / s.controller.spacecraft_rate_hz),
      rng_(s.simulation.seed * 0x100000001b3ULL + 0x5e15017ULL),  // the sensors' stream of the run's seed
      moment_rng_(s.simulation.seed * 0x100000001b3ULL + 0x3011e47ULL) {
  if (cfg_.noise && cfg_.velocity_model == "difference")
    throw std::invalid_argument("sensors.velocity_model: difference is not modelled for a spatial system yet "
                                "(use noise_model)");
  bias_radps_.fill(s.sensors.gyro.initial_bias_radps);
}

void SpatialSensors::exact(const plant::SpatialPlantState& truth, ports::SpatialSensorReadings& out) {
  out.t_s = truth.t_s;
  out.base_position_m = truth.base.position_m;
  out.base_velocity_mps = truth.base_velocity_mps;
  out.base_orientation = truth.base.orientation;
  out.base_rate_B_radps = bodyRate(truth);
  out.wheel_rate_radps = truth.wheel_rate_radps;
  out.joint_angle_rad = truth.joint_angle_rad;
  out.joint_rate_radps = truth.joint_rate_radps;
  out.ee_position_m = truth.ee.position_m;
  out.ee_orientation = truth.ee.orientation;
  out.has_target = truth.has_target;
  out.target_position_m = truth.target.position_m;
  out.target_orientation = truth.target.orientation;
  out.target_velocity_mps = truth.target_velocity_mps;
  out.target_angular_velocity_W_radps = truth.target_angular_velocity_W_radps;
  out.contact_force_W_N = truth.contact_force_W_N;
  out.contact_force_N = truth.contact_force_N;
  out.contact_moment_W_Nm = truth.contact_moment_W_Nm;
  out.gripper_closure = truth.gripper_closure;
  out.gripper_holding = truth.gripper_state == 2;
  out.gripper_missed = truth.gripper_state == 3;
}

ports::Quat SpatialSensors::turnedByNoise(const ports::Quat& q, double sigma) {
  const ports::Vec3 theta{noisy(sigma), noisy(sigma), noisy(sigma)};
  return rotateBody(q, theta);
}

void SpatialSensors::sample(const plant::SpatialPlantState& truth, bool spacecraft_tick,
                            ports::SpatialSensorReadings& out) {
  exact(truth, out);  // the switches, the sizes; what has a noise model is overwritten below
  if (!cfg_.noise) {  // ideal sensors still follow the loops' sampling: the attitude and the gyro are held
    if (spacecraft_tick || first_) {
      attitude_ = truth.base.orientation;
      rate_B_radps_ = bodyRate(truth);
    }
    out.base_orientation = attitude_;
    out.base_rate_B_radps = rate_B_radps_;
    first_ = false;
    return;
  }
  const double sp = cfg_.camera_position_sigma_m, sa = cfg_.camera_angle_sigma_rad, q = cfg_.encoder_resolution_rad;
  const double dT = cfg_.velocity_difference_period_s;
  const double s_qdot = std::sqrt(2.0 / (dT * dT) * q * q / 12.0), s_xdot = std::sqrt(2.0 / (dT * dT)) * sp;
  const double s_wdot = std::sqrt(2.0) / dT * sa;
  for (int a = 0; a < 3; ++a) {
    out.base_position_m[a] += noisy(sp);
    out.base_velocity_mps[a] += noisy(s_xdot);
    out.ee_position_m[a] += noisy(sp);
  }
  out.ee_orientation = turnedByNoise(truth.ee.orientation, sa);
  if (truth.has_target) {
    for (int a = 0; a < 3; ++a) {
      out.target_position_m[a] += noisy(sp);
      out.target_velocity_mps[a] += noisy(s_xdot);
      out.target_angular_velocity_W_radps[a] += noisy(s_wdot);
    }
    out.target_orientation = turnedByNoise(truth.target.orientation, sa);
  }
  for (std::size_t j = 0; j < out.joint_angle_rad.size(); ++j) {
    out.joint_angle_rad[j] = q * std::round(truth.joint_angle_rad[j] / q);
    out.joint_rate_radps[j] += noisy(s_qdot);
  }
  for (double& w : out.wheel_rate_radps) w += noisy(s_qdot);
  for (int a = 0; a < 3; ++a) out.contact_force_W_N[a] += noisy(cfg_.force_sigma_N);
  if (cfg_.moment_sigma_Nm > 0)
    for (int a = 0; a < 3; ++a) out.contact_moment_W_Nm[a] += cfg_.moment_sigma_Nm * moment_rng_.next();
  out.contact_force_N = std::sqrt(out.contact_force_W_N[0] * out.contact_force_W_N[0] +
                                  out.contact_force_W_N[1] * out.contact_force_W_N[1] +
                                  out.contact_force_W_N[2] * out.contact_force_W_N[2]);
  // The gyro (eq. 78 on each body axis) and the attitude integrated from it on spacecraft ticks: the rotation vector
  // of the trapezoidal mean rate over the tick, applied in the body's axes.
  const ports::Vec3 w_true = bodyRate(truth);
  if (first_) {
    attitude_ = truth.base.orientation;  // the initial attitude is known
    for (int a = 0; a < 3; ++a) rate_B_radps_[a] = w_true[a] + bias_radps_[a];
  } else if (spacecraft_tick) {
    const double dt = sc_dt_s_, su = cfg_.gyro.bias_walk_radps_per_sqrt_s, sv = cfg_.gyro.rate_noise_radps_sqrt_s;
    ports::Vec3 rate{}, step{};
    for (int a = 0; a < 3; ++a) {
      const double b_prev = bias_radps_[a];
      bias_radps_[a] += su * std::sqrt(dt) * rng_.next();
      rate[a] = w_true[a] + 0.5 * (bias_radps_[a] + b_prev) + std::sqrt(sv * sv / dt + su * su * dt / 12.0) * rng_.next();
      step[a] = 0.5 * (rate_B_radps_[a] + rate[a]) * dt;
    }
    attitude_ = rotateBody(attitude_, step);
    rate_B_radps_ = rate;
  }
  out.base_orientation = attitude_;
  out.base_rate_B_radps = rate_B_radps_;
  first_ = false;
}

}  // namespace ccsim::sensors
