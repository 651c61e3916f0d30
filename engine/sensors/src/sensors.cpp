#include "ccsim/sensors/sensors.hpp"

namespace ccsim::sensors {

Sensors::Sensors(const scenario::Scenario& scenario)
    : n_wheels_(scenario.system.wheels.size()), n_joints_(scenario.system.arm.links.size()) {}

void Sensors::sample(const plant::PlantState& truth, ports::SensorReadings& out) const {
  out.t_s = truth.t_s;
  out.base_position_m = truth.base.position_m;
  out.base_angle_rad = truth.base.angle_rad;
  out.base_velocity_mps = truth.base_velocity_mps;
  out.base_rate_radps = truth.base_rate_radps;
  out.wheel_rate_radps.resize(n_wheels_);
  for (std::size_t i = 0; i < n_wheels_; ++i) out.wheel_rate_radps[i] = truth.wheel_rate_radps[i];
  out.joint_angle_rad.resize(n_joints_);
  out.joint_rate_radps.resize(n_joints_);
  for (std::size_t i = 0; i < n_joints_; ++i) {
    out.joint_angle_rad[i] = truth.joint_angle_rad[i];
    out.joint_rate_radps[i] = truth.joint_rate_radps[i];
  }
  out.ee_position_m = truth.ee.position_m;
  out.ee_angle_rad = truth.ee.angle_rad;
  out.target_position_m = truth.target.position_m;
  out.target_angle_rad = truth.target.angle_rad;
  out.target_velocity_mps = truth.target_velocity_mps;
  out.target_rate_radps = truth.target_rate_radps;
  out.contact_force_W_N = truth.contact_force_W_N;
  out.contact_force_N = truth.contact_force_N;
}

}  // namespace ccsim::sensors
