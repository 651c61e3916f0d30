#pragma once
// joint_pd on the spatial plant (docs/control.md, "Spatial joint PD"): the planar baseline law in 3-D. Each joint
// follows a quintic from its angle at the first tick to trajectory.joint_goal_deg, τ_i = J_i (q̈_d + 2ζω_n (q̇_d − q̇)
// + ω_n² (q_d − q)), its gain inertia J_i the joint's composite inertia about its axis, M_q(i, i) of the believed model
// at the initial configuration (the planar law's outboard inertia, in 3-D and bent as the arm starts). The wheels
// hold the base attitude measured at the first tick: the base torque −J_b (ω_b,n² e + 2ζ_b ω_b,n ω_b), e the rotation
// vector from the held attitude to the measured one and ω_b the gyro's rate (both W), J_b the rotational inertia the
// base shows to the wheels' torques about the system's CoM (the arm locked, the wheels free to spin: M_q's base block
// with the wheels' coordinates eliminated, then its Schur complement, at the initial configuration), made by
// the minimum-norm wheel torques τ_rw = A⁺ J_b (ω_n² e + 2ζω_n ω_b), A the wheels' axes in W (a wheel's reaction on the
// base is −τ a). It sees only ports::SpatialSensorReadings. Sized in the constructor: no heap allocation per update.
#include <Eigen/Dense>
#include <memory>

#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/ports/spatial_ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::control {

struct SpatialJointPdConfig {
  double path_start_s = 0, path_duration_s = 1;
  Eigen::VectorXd q_goal;          // one per joint (rad)
  double wn = 1, zeta = 1;         // controller.joint_pd
  double wn_b = 1, zeta_b = 1;     // controller.attitude
  Eigen::VectorXd q_initial;       // the configuration the gain inertias are taken at (the scenario's initial one)
  Eigen::Quaterniond base_initial = Eigen::Quaterniond::Identity();
};

// What the law aimed at and measured on its last tick (telemetry).
struct SpatialJointPdTargets {
  Eigen::VectorXd q_d;                                 // the path's joint angles
  Eigen::Vector3d e_base = Eigen::Vector3d::Zero();    // the attitude error: a rotation vector, W (rad)
};

class SpatialJointPd {
 public:
  // Throws std::invalid_argument: a model that is not spatial, a goal of the wrong size, wheels whose axes span fewer
  // than three directions (the attitude cannot be held).
  SpatialJointPd(const model::Model& model, SpatialJointPdConfig config);
  // One manipulator tick (spacecraft_tick: the wheel torques are solved too, else held). Throws std::invalid_argument
  // for readings of the wrong size.
  void update(const ports::SpatialSensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out);
  const SpatialJointPdTargets& targets() const { return targets_; }
  const Eigen::VectorXd& jointInertias() const { return J_; }       // kg m²
  const Eigen::Matrix3d& attitudeInertia() const { return J_b_; }   // kg m², W at the initial attitude

 private:
  SpatialJointPdConfig cfg_;
  Eigen::VectorXd J_;
  Eigen::Matrix3d J_b_ = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd allocation_B_;  // A_B⁺: wheels × 3, the wheels' axes in the base frame, pseudo-inverted
  Eigen::VectorXd q_start_, wheel_torque_;
  Eigen::Quaterniond held_ = Eigen::Quaterniond::Identity();
  bool started_ = false;
  SpatialJointPdTargets targets_;
};

// The scenario's spatial joint_pd (the believed model, conditions.uncertainty applied). Throws std::invalid_argument
// naming the key: trajectory.joint_goal_deg missing or not one angle a joint.
std::unique_ptr<SpatialJointPd> makeSpatialJointPd(const scenario::Scenario& s);

}  // namespace ccsim::control
