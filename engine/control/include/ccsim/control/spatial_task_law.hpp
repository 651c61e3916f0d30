#pragma once
// The paper's task-space laws on the spatial plant (docs/control.md, "Spatial task-space laws"): the model-based PD
// (eqs. 81–84), classical impedance (85–90) and the CCC (38–49, 66–76), through the generic task core (task_core.hpp)
// on the spatial model's reduced Euler-angle dynamics, z = [θ_b, r_e, θ_e] (ZYX Euler angles of the base and of the
// EE frame, the EE point in W). They see only ports::SpatialSensorReadings: the attitude (gyro integrated), the EE's
// 6-D pose (camera) for z, the encoders and the gyro for ż through the model, the target's pose and twist (camera) for
// the contact target, the wrist's force. The free-space path: the quintic of eq. 57 from the EE pose measured at the
// first tick to trajectory.ee_goal_xyz_m and ee_goal_rpy_deg (each Euler angle's span the short way round); the base
// attitude held at its first measured value. In contact (impedance, CCC) the contact target x_e,d^c is the target's
// fixture point and the EE's goal orientation carried with the target (eq. 63 in 3-D), F_des = f_d w2 n along the
// fixture's normal (eq. 66). Everything is sized in the constructor: no heap allocation per update.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "ccsim/control/gains.hpp"
#include "ccsim/control/task_core.hpp"
#include "ccsim/control/task_law.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/ports/spatial_ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::control {

struct SpatialTaskConfig : TaskLawParams {
  double path_start_s = 0, path_duration_s = 1;
  Eigen::Vector3d ee_goal_m = Eigen::Vector3d::Zero();
  bool hold_ee_orientation = true;   // no rpy goal: the EE keeps the orientation measured at the first tick
  Eigen::Vector3d ee_goal_euler = Eigen::Vector3d::Zero();  // ZYX [φ, θ, ψ] (rad)
  // The attitude rows: on the quaternion (rotation-vector errors in the twist form v_cont = [ω_b, v_e, ω_e], no
  // singular pitch; the default) or on the ZYX Euler angles of eqs. 31–37 as the paper writes them.
  bool quaternion_attitude = true;
  Eigen::Vector3d fixture_point_T = Eigen::Vector3d::Zero();   // the contact target on the target, target frame
  Eigen::Vector3d fixture_normal_T = Eigen::Vector3d::UnitZ(); // unit, into the target, target frame
};

// What the law aimed at and measured on its last tick (telemetry).
struct SpatialTaskTargets {
  Eigen::Vector3d base_euler_d = Eigen::Vector3d::Zero();   // the held attitude
  Eigen::Vector3d ee_position_d = Eigen::Vector3d::Zero();  // x_e,d: the path, blended with the contact target
  Eigen::Vector3d ee_euler_d = Eigen::Vector3d::Zero();
  Eigen::VectorXd e;  // z − z_d: the attitude error (rotation vector, W; or Euler angles), r_e, the EE's (rad, m, rad)
  double contact_weight = 0;                                // w2 (eq. 75)
  double desired_force_N = 0;                               // |F_des|
};

class SpatialTaskController {
 public:
  SpatialTaskController(model::Model model, SpatialTaskConfig config);
  // One manipulator-loop tick (spacecraft_tick: the wheel torques are solved too, else held; docs/control.md
  // point 11). Throws std::invalid_argument for readings of the wrong size.
  void update(const ports::SpatialSensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out);
  const SpatialTaskTargets& targets() const { return targets_; }
  const model::Model& model() const { return model_; }

 private:
  void measure(const ports::SpatialSensorReadings& r);
  void quaternionRows(const ports::SpatialSensorReadings& r, const Eigen::Matrix3d& R_ed, const Eigen::Vector3d& w_ed,
                      const Eigen::Vector3d& wd_ed);
  // The contact target (eq. 63 in 3-D) and its rates from the target's measured pose and twist.
  void contactTarget(const ports::SpatialSensorReadings& r, Eigen::Matrix<double, 6, 1>& x_c,
                     Eigen::Matrix<double, 6, 1>& xd_c) const;

  model::Model model_;
  model::Data data_;
  SpatialTaskConfig cfg_;
  TaskCore core_;
  model::State state_;
  Eigen::VectorXd z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, v_q_, force_, f_des_;
  Eigen::Vector3d x_in_ = Eigen::Vector3d::Zero(), euler_in_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_goal_T_ = Eigen::Matrix3d::Identity();  // the EE's goal orientation in the target's frame
  Eigen::Matrix3d R_b0_ = Eigen::Matrix3d::Identity(), R_in_ = Eigen::Matrix3d::Identity();  // first attitude, EE
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();           // the path's turn from R_in_ to the goal, R_in_'s axes
  bool started_ = false;
  SpatialTaskTargets targets_;
};

// The spatial law of the scenario: controller.law mbpd, impedance or ccc on a spatial system (the model is the
// believed system's, conditions.uncertainty applied). Throws std::invalid_argument naming the key for anything else.
std::unique_ptr<SpatialTaskController> makeSpatialController(const scenario::Scenario& s);

}  // namespace ccsim::control
