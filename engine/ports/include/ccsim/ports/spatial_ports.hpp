#pragma once
// What crosses between the spatial plant and its controller (design.md: ports, not reach-through), in 3-D: the
// sensor outputs a spatial law sees. The commands are ports::ActuatorCommand (ports.hpp), already sized by the system
// (one torque per wheel and per joint, any dimension). Positions in W (m), quaternions [w, x, y, z] body to W.
// docs/sensors.md, "Spatial sensors", states each sensor's model.
#include <array>
#include <vector>

namespace ccsim::ports {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;

struct SpatialSensorReadings {
  double t_s = 0;
  Vec3 base_position_m{};                 // camera
  Vec3 base_velocity_mps{};               // its rate (the eq. 77 noise model)
  Quat base_orientation{1, 0, 0, 0};      // the attitude, from the gyro integrated from the known initial attitude
  Vec3 base_rate_B_radps{};               // the 3-axis gyro, base axes (bias included)
  std::vector<double> wheel_rate_radps;   // relative to the base, one per wheel
  std::vector<double> joint_angle_rad;    // encoders
  std::vector<double> joint_rate_radps;
  Vec3 ee_position_m{};                   // camera, 6-D pose
  Quat ee_orientation{1, 0, 0, 0};
  bool has_target = false;                // camera, 6-D pose and twist (W)
  Vec3 target_position_m{};
  Quat target_orientation{1, 0, 0, 0};
  Vec3 target_velocity_mps{};
  Vec3 target_angular_velocity_W_radps{};
  // Wrist F/T, six axes: the force the EE exerts ON THE TARGET (W), its magnitude, and its moment about the EE point (W).
  Vec3 contact_force_W_N{};
  double contact_force_N = 0;
  Vec3 contact_moment_W_Nm{};
  // The gripper's finger switches (closure 0 open .. 1 closed; holding; closed on nothing).
  double gripper_closure = 0;
  bool gripper_holding = false;
  bool gripper_missed = false;
};

}  // namespace ccsim::ports
