#include "actuators.hpp"

#include <algorithm>
#include <cmath>

namespace ccsim::plant {
namespace {

// The drive's torque: the command within +-max (flagged when it was outside).
double clampTorque(double command_Nm, double max_Nm, bool& saturated) {
  saturated = std::fabs(command_Nm) > max_Nm;
  return std::clamp(command_Nm, -max_Nm, max_Nm);
}

}  // namespace

Actuators::Actuators(bool limits, std::vector<double> joint_max_Nm, std::vector<double> wheel_max_Nm,
                     std::vector<double> wheel_max_rate_radps)
    : limits_(limits),
      joint_max_Nm_(std::move(joint_max_Nm)),
      wheel_max_Nm_(std::move(wheel_max_Nm)),
      wheel_max_rate_radps_(std::move(wheel_max_rate_radps)) {
  for (auto* v : {&joint_max_Nm_, &wheel_max_Nm_, &wheel_max_rate_radps_})
    for (double& x : *v)
      if (!(x > 0)) x = INFINITY;
  size();
}

Actuators::Actuators(const Description& description) : limits_(description.drive_limits) {
  for (const auto& l : description.arm.links) joint_max_Nm_.push_back(l.max_torque_Nm);
  for (const auto& w : description.wheels) {
    wheel_max_Nm_.push_back(w.max_torque_Nm);
    wheel_max_rate_radps_.push_back(w.max_momentum_Nms / w.spin_inertia_kgm2);  // h = I_w w
  }
  size();
}

void Actuators::size() {
  joint_applied_Nm_.assign(joint_max_Nm_.size(), 0.0);
  wheel_applied_Nm_.assign(wheel_max_Nm_.size(), 0.0);
  joint_torque_sat_.assign(joint_max_Nm_.size(), false);
  wheel_torque_sat_.assign(wheel_max_Nm_.size(), false);
  wheel_speed_sat_.assign(wheel_max_Nm_.size(), false);
}

void Actuators::apply(const ports::ActuatorCommand& command, btMultiBody& chaser) {
  const int n_wheels = static_cast<int>(wheel_max_Nm_.size());
  for (int w = 0; w < n_wheels; ++w) {
    const auto i = static_cast<std::size_t>(w);
    double tau = command.wheel_torque_Nm[i];
    if (limits_) {
      bool sat = false;
      tau = clampTorque(tau, wheel_max_Nm_[i], sat);
      wheel_torque_sat_[i] = sat;
      // At its speed limit the wheel gets no torque that would spin it further (the drive's speed loop); a torque
      // that slows it down passes. The rate may pass the limit by one step's increment, never by more.
      const double rate = chaser.getJointVel(w);
      const bool at_limit = std::fabs(rate) >= wheel_max_rate_radps_[i] && tau * rate > 0;
      wheel_speed_sat_[i] = at_limit;
      if (at_limit) tau = 0;
    }
    wheel_applied_Nm_[i] = tau;
    chaser.addJointTorque(w, btScalar(tau));
  }
  for (std::size_t j = 0; j < joint_max_Nm_.size(); ++j) {
    double tau = command.joint_torque_Nm[j];
    if (limits_) {
      bool sat = false;
      tau = clampTorque(tau, joint_max_Nm_[j], sat);
      joint_torque_sat_[j] = sat;
    }
    joint_applied_Nm_[j] = tau;
    chaser.addJointTorque(n_wheels + static_cast<int>(j), btScalar(tau));
  }
}

void Actuators::read(PlantState& s) const {
  s.joint_torque_applied_Nm = joint_applied_Nm_;
  s.wheel_torque_applied_Nm = wheel_applied_Nm_;
  s.joint_torque_saturated = joint_torque_sat_;
  s.wheel_torque_saturated = wheel_torque_sat_;
  s.wheel_speed_saturated = wheel_speed_sat_;
}

}  // namespace ccsim::plant
