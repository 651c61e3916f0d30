#include "ccsim/control/spatial_task_law.hpp"

#include <cmath>
#include <stdexcept>

#include "ccsim/control/trajectory.hpp"
#include "ccsim/model/from_scenario.hpp"

namespace ccsim::control {
namespace {

Eigen::Matrix3d rotationOf(const ports::Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

}  // namespace

SpatialMbpdController::SpatialMbpdController(model::Model model, SpatialMbpdConfig config)
    : model_(std::move(model)), data_(model_), cfg_(config), core_(model_) {
  if (model_.dimension() != model::Dimension::Spatial)
    throw std::invalid_argument("spatial mbpd: the model is not spatial");
  const int nc = model_.nControlled();
  for (Eigen::VectorXd* v : {&z_, &z_dot_, &z_d_, &z_d_dot_, &z_d_ddot_}) v->setZero(nc);
  v_q_.setZero(model_.nv());
  zero_task_.setZero(model_.nTask());
  state_.q_rw.setZero(model_.nWheels());
  state_.qd_rw.setZero(model_.nWheels());
  state_.q.setZero(model_.nJoints());
  state_.qd.setZero(model_.nJoints());
  targets_.e.setZero(nc);
}

void SpatialMbpdController::update(const ports::SpatialSensorReadings& r, bool spacecraft_tick,
                                   ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  if (static_cast<int>(r.joint_angle_rad.size()) != nj || static_cast<int>(r.joint_rate_radps.size()) != nj ||
      static_cast<int>(r.wheel_rate_radps.size()) != nw)
    throw std::invalid_argument("spatial mbpd: readings have the wrong number of joints or wheels");
  // The controller's state, from the sensors only: the base pose from the camera and the integrated gyro, its rate
  // from the gyro (turned into W), the wheels and joints from their encoders.
  const Eigen::Matrix3d R_WB = rotationOf(r.base_orientation);
  state_.p_WB = Eigen::Vector3d(r.base_position_m[0], r.base_position_m[1], r.base_position_m[2]);
  state_.q_WB = Eigen::Quaterniond(R_WB);
  state_.v_WB = Eigen::Vector3d(r.base_velocity_mps[0], r.base_velocity_mps[1], r.base_velocity_mps[2]);
  state_.omega_W = R_WB * Eigen::Vector3d(r.base_rate_B_radps[0], r.base_rate_B_radps[1], r.base_rate_B_radps[2]);
  for (int w = 0; w < nw; ++w) state_.qd_rw(w) = r.wheel_rate_radps[static_cast<std::size_t>(w)];
  for (int j = 0; j < nj; ++j) {
    state_.q(j) = r.joint_angle_rad[static_cast<std::size_t>(j)];
    state_.qd(j) = r.joint_rate_radps[static_cast<std::size_t>(j)];
  }
  model::computeReduced(model_, data_, state_);
  // z: the attitude, and the EE's pose as the camera sees it; ż through the model (eq. 46).
  v_q_ << state_.v_WB, state_.omega_W, state_.qd_rw, state_.qd;
  measuredTaskCoordinates(model_, data_, v_q_, z_, z_dot_);
  const Eigen::Vector3d x_e(r.ee_position_m[0], r.ee_position_m[1], r.ee_position_m[2]);
  const Eigen::Vector3d euler_e = model::eulerZyx(rotationOf(r.ee_orientation));
  z_.segment<3>(3) = x_e;
  z_.tail<3>() = euler_e;
  if (!started_) {
    x_in_ = x_e;
    euler_in_ = euler_e;
    targets_.base_euler_d = z_.head<3>();
    started_ = true;
  }
  // The path (eq. 57, sign fixed): the EE point and its Euler angles, each angle's span the short way round.
  const Scaling sc = quinticScaling(r.t_s, cfg_.path_start_s, cfg_.path_duration_s);
  const Eigen::Vector3d span_x = cfg_.ee_goal_m - x_in_;
  Eigen::Vector3d span_a = Eigen::Vector3d::Zero();
  if (!cfg_.hold_ee_orientation)
    for (int i = 0; i < 3; ++i) span_a(i) = std::remainder(cfg_.ee_goal_euler(i) - euler_in_(i), 2 * M_PI);
  targets_.ee_position_d = x_in_ + sc.s * span_x;
  targets_.ee_euler_d = euler_in_ + sc.s * span_a;
  z_d_ << targets_.base_euler_d, targets_.ee_position_d, targets_.ee_euler_d;
  z_d_dot_ << Eigen::Vector3d::Zero(), sc.s_dot * span_x, sc.s_dot * span_a;
  z_d_ddot_ << Eigen::Vector3d::Zero(), sc.s_ddot * span_x, sc.s_ddot * span_a;
  core_.law(data_, z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, cfg_.gains, cfg_.gains, zero_task_, zero_task_, false,
            ForceCompensation::Cancel);
  core_.allocate(data_, spacecraft_tick);
  const Eigen::VectorXd& q_c = core_.qC();
  out.wheel_torque_Nm.resize(static_cast<std::size_t>(nw));
  out.joint_torque_Nm.resize(static_cast<std::size_t>(nj));
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = q_c(w);
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = q_c(nw + j);
  targets_.e = core_.e();
}

std::unique_ptr<SpatialMbpdController> makeSpatialController(const scenario::Scenario& s) {
  if (s.controller.law != "mbpd")
    throw std::invalid_argument("controller.law: " + s.controller.law +
                                " does not run a spatial system yet: mbpd (or none, the actuators off) does");
  if (!s.trajectory.has_ee_goal_xyz)
    throw std::invalid_argument("trajectory.ee_goal_xyz_m: a spatial mbpd needs the EE's goal point (m, world)");
  SpatialMbpdConfig cfg;
  cfg.gains = pdGains(s.controller.mbpd.damping_ratio, s.controller.mbpd.natural_frequency_radps);
  cfg.path_start_s = s.trajectory.start_s;
  cfg.path_duration_s = s.trajectory.duration_s;
  const auto& g = s.trajectory.ee_goal_xyz_m;
  cfg.ee_goal_m = Eigen::Vector3d(g[0], g[1], g[2]);
  cfg.hold_ee_orientation = !s.trajectory.has_ee_goal_rpy;
  const auto& a = s.trajectory.ee_goal_rpy_rad;
  cfg.ee_goal_euler = Eigen::Vector3d(a[0], a[1], a[2]);  // roll, pitch, yaw about W's x, y, z: ZYX [φ, θ, ψ]
  return std::make_unique<SpatialMbpdController>(model::Model::build(model::describe(model::believedSystem(s))), cfg);
}

}  // namespace ccsim::control
