#pragma once
// The model-based PD (eqs. 81–84) on the spatial plant (docs/control.md, "Spatial MBPD"): the generic task core
// (task_core.hpp) on the spatial model's reduced Euler-angle dynamics, z = [θ_b, r_e, θ_e] (ZYX Euler angles of the
// base and of the EE frame, the EE point in W). It sees only ports::SpatialSensorReadings: the attitude (gyro
// integrated), the EE's 6-D pose (camera) for z, the encoders and the gyro for ż through the model. The path:
// the quintic of eq. 57 from the EE pose measured at the first tick to trajectory.ee_goal_xyz_m and ee_goal_rpy_deg
// (the Euler angles' span on the short way round); the base attitude held at its first measured value.
// Everything is sized in the constructor: no heap allocation per update.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "ccsim/control/gains.hpp"
#include "ccsim/control/task_core.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/ports/spatial_ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::control {

struct SpatialMbpdConfig {
  ImpedanceGains gains;              // the unit-mass PD on every controlled coordinate (eqs. 83–84)
  double path_start_s = 0, path_duration_s = 1;
  Eigen::Vector3d ee_goal_m = Eigen::Vector3d::Zero();
  bool hold_ee_orientation = true;   // no rpy goal: the EE keeps the orientation measured at the first tick
  Eigen::Vector3d ee_goal_euler = Eigen::Vector3d::Zero();  // ZYX [φ, θ, ψ] (rad)
};

// What the law aimed at and measured on its last tick (telemetry).
struct SpatialTaskTargets {
  Eigen::Vector3d base_euler_d = Eigen::Vector3d::Zero();   // the held attitude
  Eigen::Vector3d ee_position_d = Eigen::Vector3d::Zero();  // the path now
  Eigen::Vector3d ee_euler_d = Eigen::Vector3d::Zero();
  Eigen::VectorXd e;                                        // z − z_d: [θ_b, r_e, θ_e] (rad, m, rad)
};

class SpatialMbpdController {
 public:
  SpatialMbpdController(model::Model model, SpatialMbpdConfig config);
  // One manipulator-loop tick (spacecraft_tick: the wheel torques are solved too, else held; docs/control.md
  // point 11). Throws std::invalid_argument for readings of the wrong size.
  void update(const ports::SpatialSensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out);
  const SpatialTaskTargets& targets() const { return targets_; }
  const model::Model& model() const { return model_; }

 private:
  model::Model model_;
  model::Data data_;
  SpatialMbpdConfig cfg_;
  TaskCore core_;
  model::State state_;
  Eigen::VectorXd z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, v_q_, zero_task_;
  Eigen::Vector3d x_in_ = Eigen::Vector3d::Zero(), euler_in_ = Eigen::Vector3d::Zero();
  bool started_ = false;
  SpatialTaskTargets targets_;
};

// The spatial law of the scenario: controller.law mbpd on a spatial system (the model is the believed system's,
// conditions.uncertainty applied). Throws std::invalid_argument naming the key for anything else.
std::unique_ptr<SpatialMbpdController> makeSpatialController(const scenario::Scenario& s);

}  // namespace ccsim::control
