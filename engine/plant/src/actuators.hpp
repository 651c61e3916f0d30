#pragma once
// The drives between the controller's command and the multibody (docs/plant.md "Actuator limits"): each joint torque
// clamped to +-max_torque_Nm, each wheel torque too, and no wheel torque that would drive a wheel beyond its momentum
// capacity (|rate relative to the base| >= max_momentum_Nms / I_w). Applied every plant step, on the wheels' rates of
// that step. Internal to engine/plant (Bullet stays behind plant.hpp).
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/plant/description.hpp"

namespace ccsim::plant {

class Actuators {
 public:
  // Wheels are the chaser's links 0..n_wheels-1, joints the links n_wheels.. (plant.cpp's layout).
  explicit Actuators(const Description& description);
  // The same drives from their limits (the spatial plant: its wheels links 0.., its joints after them); a limit of 0
  // or less does not limit (infinite).
  Actuators(bool limits, std::vector<double> joint_max_Nm, std::vector<double> wheel_max_Nm,
            std::vector<double> wheel_max_rate_radps);

  // Before a step: the torques the drives deliver for `command` at the chaser's current wheel rates, added to it.
  void apply(const ports::ActuatorCommand& command, btMultiBody& chaser);

  // The torques of the last apply() and whether each drive limited them.
  void read(PlantState& s) const;
  const std::vector<double>& jointApplied() const { return joint_applied_Nm_; }
  const std::vector<double>& wheelApplied() const { return wheel_applied_Nm_; }
  const std::vector<bool>& jointSaturated() const { return joint_torque_sat_; }
  const std::vector<bool>& wheelSaturated() const { return wheel_torque_sat_; }
  const std::vector<bool>& wheelSpeedSaturated() const { return wheel_speed_sat_; }

 private:
  void size();  // the applied torques and flags, one per drive
  bool limits_;
  std::vector<double> joint_max_Nm_, wheel_max_Nm_, wheel_max_rate_radps_;
  std::vector<double> joint_applied_Nm_, wheel_applied_Nm_;
  std::vector<bool> joint_torque_sat_, wheel_torque_sat_, wheel_speed_sat_;
};

}  // namespace ccsim::plant
