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

  // Before a step: the torques the drives deliver for `command` at the chaser's current wheel rates, added to it.
  void apply(const ports::ActuatorCommand& command, btMultiBody& chaser);

  // The torques of the last apply() and whether each drive limited them.
  void read(PlantState& s) const;

 private:
  bool limits_;
  std::vector<double> joint_max_Nm_, wheel_max_Nm_, wheel_max_rate_radps_;
  std::vector<double> joint_applied_Nm_, wheel_applied_Nm_;
  std::vector<bool> joint_torque_sat_, wheel_torque_sat_, wheel_speed_sat_;
};

}  // namespace ccsim::plant
