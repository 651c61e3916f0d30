#include "ccsim/control/joint_pd.hpp"

#include <cmath>
#include <stdexcept>

#include "ccsim/control/capture_law.hpp"
#include "ccsim/control/task_law.hpp"
#include "ccsim/control/trajectory.hpp"

namespace ccsim::control {

JointPdController::JointPdController(const scenario::Scenario& s)
    : path_(s.trajectory),
      q_start_(s.system.arm.initial_angles_rad),
      wn_(s.controller.joint_pd.natural_frequency_radps),
      zeta_(s.controller.joint_pd.damping_ratio),
      wn_b_(s.controller.attitude.natural_frequency_radps),
      zeta_b_(s.controller.attitude.damping_ratio),
      base_angle_hold_rad_(s.system.base.angle_rad) {
  const auto& links = s.system.arm.links;
  const std::size_t n = links.size();
  joint_inertia_.assign(n, 0.0);
  // Joint i's outboard inertia with the arm straight: sum of I_k + m_k d_k² over links k >= i.
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0;  // distance from joint i to the current link's joint
    for (std::size_t k = i; k < n; ++k) {
      const double to_com = d + links[k].joint_to_com_m;
      joint_inertia_[i] += links[k].inertia_kgm2 + links[k].mass_kg * to_com * to_com;
      d = to_com + links[k].com_to_next_m;
    }
  }
  // The whole system locked, about the base CoM, arm straight along the base +y.
  attitude_inertia_ = s.system.base.inertia_kgm2;
  double y = std::hypot(s.system.arm.mount_m[0], s.system.arm.mount_m[1]);
  for (const auto& l : links) {
    const double y_com = y + l.joint_to_com_m;
    attitude_inertia_ += l.inertia_kgm2 + l.mass_kg * y_com * y_com;
    y = y_com + l.com_to_next_m;
  }
  targets_.joint_angle_rad = q_start_;
  targets_.base_angle_rad = base_angle_hold_rad_;
}

void JointPdController::update(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const std::size_t n = q_start_.size();
  if (r.joint_angle_rad.size() != n || r.joint_rate_radps.size() != n)
    throw std::invalid_argument("joint_pd: readings have the wrong number of joints");
  const Scaling sc = quinticScaling(r.t_s, path_.start_s, path_.duration_s);
  out.joint_torque_Nm.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double span = path_.joint_goal_rad[i] - q_start_[i];
    const double q_d = q_start_[i] + sc.s * span;
    const double qd_d = sc.s_dot * span;
    const double qdd_d = sc.s_ddot * span;
    const double J = joint_inertia_[i];
    targets_.joint_angle_rad[i] = q_d;
    // J q̈_d + J (2ζω_n ė + ω_n² e): critically damped error dynamics for a decoupled joint of inertia J.
    out.joint_torque_Nm[i] = J * (qdd_d + 2 * zeta_ * wn_ * (qd_d - r.joint_rate_radps[i]) +
                                  wn_ * wn_ * (q_d - r.joint_angle_rad[i]));
  }
  if (spacecraft_tick) {
    const double e = std::remainder(r.base_angle_rad - base_angle_hold_rad_, 2 * M_PI);
    // The wheel's reaction on the base is −τ_rw: τ_rw = J_b (ω_n² e + 2ζω_n θ̇_b).
    held_wheel_torque_Nm_ = attitude_inertia_ * (wn_b_ * wn_b_ * e + 2 * zeta_b_ * wn_b_ * r.base_rate_radps);
  }
  out.wheel_torque_Nm.assign(r.wheel_rate_radps.size(), 0.0);
  if (!out.wheel_torque_Nm.empty()) out.wheel_torque_Nm[0] = held_wheel_torque_Nm_;
}

std::unique_ptr<Controller> makeController(const scenario::Scenario& s) {
  if (s.controller.law == "joint_pd") return std::make_unique<JointPdController>(s);
  if (s.controller.law == "ccc_robust") return std::make_unique<CaptureController>(s);
  return makeTaskSpaceController(s);
}

}  // namespace ccsim::control
