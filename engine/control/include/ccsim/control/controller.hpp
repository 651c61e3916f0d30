#pragma once
// Control laws behind one interface. A controller sees only SensorReadings and writes an
// ActuatorCommand; it keeps its own model, built from the scenario's description.
#include <memory>
#include <string>
#include <vector>

#include "ccsim/ports/ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::control {

// What a law was aiming at on its last tick, for telemetry (radians, metres).
struct ControlTargets {
  std::vector<double> joint_angle_rad;  // desired joint angles (empty if the law has none)
  double base_angle_rad = 0;            // desired attitude
  std::vector<double> ee_pose;          // desired EE pose x_e,d: planar [x, y, θ] (empty for joint laws)
  std::vector<double> ee_error;         // e_e = x_e − x_e,d as the controller measured it
  double contact_weight = 0;            // w2 of eq. 75 (0 free space … 1 contact)
  double desired_force_N = 0;           // |F_des| of eq. 66
  // The law's own phase (ccc_robust; docs/control.md): 0 free space (path and final approach), 1 contact,
  // 2 grasping (the close command sent), 3 captured (the gripper holds; stabilisation), 4 missed (closed on nothing).
  int phase = 0;
  // ccc_robust: the capture's outcome so far (pending, captured, missed, aborted) and why, the final approaches begun
  // and the faults answered by a back-off (docs/control.md, "Supervisor"). String literals; empty for other laws.
  const char* outcome = "";
  const char* outcome_reason = "";
  int attempts = 0, faults = 0;
  // ccc_robust with rendezvous: the last approach planned, its duration and the peak wheel torque it was predicted to
  // ask for holding the attitude (0 without the actuator limits).
  double approach_duration_s = 0, approach_wheel_torque_Nm = 0;
};

class CaptureSupervisor;

class Controller {
 public:
  virtual ~Controller() = default;
  // One manipulator-loop tick. `spacecraft_tick` is true on the ticks where the slower spacecraft
  // loop also runs; between those the wheel torque is held (zero-order hold).
  virtual void update(const ports::SensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out) = 0;
  virtual const ControlTargets& targets() const = 0;
  virtual std::string name() const = 0;
  // The capture's supervisor, for its record of transitions (ccc_robust with rendezvous; nullptr otherwise).
  virtual const CaptureSupervisor* supervisor() const { return nullptr; }
};

// Builds the law named by scenario.controller.law. Throws std::invalid_argument for an unknown law.
std::unique_ptr<Controller> makeController(const scenario::Scenario& scenario);

}  // namespace ccsim::control
