#pragma once
// joint_pd: a joint-space PD law on a quintic joint path with inertia feed-forward, plus a
// reaction-wheel PD that holds the initial base attitude. The baseline law of the end-to-end path;
// gains come from a (ζ, ω_n) specification and each joint's outboard inertia with the arm straight.
#include <vector>

#include "ccsim/control/controller.hpp"

namespace ccsim::control {

class JointPdController final : public Controller {
 public:
  explicit JointPdController(const scenario::Scenario& scenario);
  void update(const ports::SensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out) override;
  const ControlTargets& targets() const override { return targets_; }
  std::string name() const override { return "joint_pd"; }

  // Gain-scaling inertias (kg m^2): joint i's outboard links about joint i, arm straight;
  // the attitude loop's whole locked system about the base CoM, arm straight.
  const std::vector<double>& jointInertias() const { return joint_inertia_; }
  double attitudeInertia() const { return attitude_inertia_; }

 private:
  scenario::Trajectory path_;
  std::vector<double> q_start_;
  std::vector<double> joint_inertia_;
  double attitude_inertia_ = 0;
  double wn_ = 0, zeta_ = 0, wn_b_ = 0, zeta_b_ = 0;
  double base_angle_hold_rad_ = 0;
  double held_wheel_torque_Nm_ = 0;
  ControlTargets targets_;
};

}  // namespace ccsim::control
