#include "ccsim/control/spatial_task_law.hpp"

#include <cmath>
#include <stdexcept>

#include "ccsim/control/trajectory.hpp"
#include "ccsim/model/arrays.hpp"
#include "ccsim/model/from_scenario.hpp"

namespace ccsim::control {
namespace {

Eigen::Matrix3d rotationOf(const ports::Quat& q) {
  return model::toQuaternion(q).normalized().toRotationMatrix();
}
// Angles a taken to the 2π-branch nearest `near` (the error is then the short way round).
Eigen::Vector3d nearest(const Eigen::Vector3d& a, const Eigen::Vector3d& near) {
  Eigen::Vector3d r;
  for (int i = 0; i < 3; ++i) r(i) = near(i) + std::remainder(a(i) - near(i), 2 * M_PI);
  return r;
}

}  // namespace

SpatialTaskController::SpatialTaskController(model::Model model, SpatialTaskConfig config)
    : model_(std::move(model)), data_(model_), cfg_(config), core_(model_) {
  if (model_.dimension() != model::Dimension::Spatial)
    throw std::invalid_argument("spatial task law: the model is not spatial");
  const int nc = model_.nControlled(), nt = model_.nTask();
  for (Eigen::VectorXd* v : {&z_, &z_dot_, &z_d_, &z_d_dot_, &z_d_ddot_}) v->setZero(nc);
  v_q_.setZero(model_.nv());
  force_.setZero(nt);
  f_des_.setZero(nt);
  state_.q_rw.setZero(model_.nWheels());
  state_.qd_rw.setZero(model_.nWheels());
  state_.q.setZero(model_.nJoints());
  state_.qd.setZero(model_.nJoints());
  targets_.e.setZero(nc);
  cfg_.fixture_normal_T.normalize();
}

// The controller's state, from the sensors only: the base pose from the camera and the integrated gyro, its rate from
// the gyro (turned into W), the wheels and joints from their encoders; then the model, z and ż (eq. 46), z from the
// attitude and the EE's pose as the camera sees it.
void SpatialTaskController::measure(const ports::SpatialSensorReadings& r) {
  state_.setSpatial(r.base_position_m, r.base_orientation, r.base_velocity_mps, r.base_rate_B_radps, r.wheel_rate_radps,
                    r.joint_angle_rad, r.joint_rate_radps);
  v_q_ << state_.v_WB, state_.omega_W, state_.qd_rw, state_.qd;
  if (cfg_.quaternion_attitude) {  // v_cont = [ω_b, v_e, ω_e]: z's angle rows are filled against the desired pose
    model::computeReducedTwist(model_, data_, state_);
    z_dot_.head<3>() = state_.omega_W;
    z_dot_.tail<6>().noalias() = data_.J_e * v_q_;
  } else {
    model::computeReduced(model_, data_, state_);
    measuredTaskCoordinates(model_, data_, v_q_, z_, z_dot_);
    z_.tail<3>() = model::eulerZyx(rotationOf(r.ee_orientation));
  }
  z_.segment<3>(3) = model::toVector(r.ee_position_m);
}

// The attitude rows on the quaternion (docs/control.md, "Spatial task-space laws"): z's angle rows are the rotation
// vectors of the measured orientations relative to the desired ones (world axes) and z_d's are 0, so the core's
// e = z − z_d is that error; ż's are the measured angular velocities, ż_d's and z̈_d's the desired ones.
void SpatialTaskController::quaternionRows(const ports::SpatialSensorReadings& r, const Eigen::Matrix3d& R_ed,
                                           const Eigen::Vector3d& w_ed, const Eigen::Vector3d& wd_ed) {
  const Eigen::AngleAxisd base_error(rotationOf(r.base_orientation) * R_b0_.transpose());
  const Eigen::AngleAxisd ee_error(rotationOf(r.ee_orientation) * R_ed.transpose());
  z_.head<3>() = base_error.angle() * base_error.axis();
  z_.tail<3>() = ee_error.angle() * ee_error.axis();
  z_d_.head<3>().setZero();
  z_d_.tail<3>().setZero();
  z_d_dot_.head<3>().setZero();
  z_d_dot_.tail<3>() = w_ed;
  z_d_ddot_.head<3>().setZero();
  z_d_ddot_.tail<3>() = wd_ed;
}

void SpatialTaskController::contactTarget(const ports::SpatialSensorReadings& r, Eigen::Matrix<double, 6, 1>& x_c,
                                          Eigen::Matrix<double, 6, 1>& xd_c) const {
  const Eigen::Matrix3d R_WT = rotationOf(r.target_orientation);
  const Eigen::Vector3d arm = R_WT * cfg_.fixture_point_T, w_T = model::toVector(r.target_angular_velocity_W_radps);
  x_c.head<3>() = model::toVector(r.target_position_m) + arm;
  xd_c.head<3>() = model::toVector(r.target_velocity_mps) + w_T.cross(arm);
  if (cfg_.quaternion_attitude) {  // the orientation is blended on the quaternion (update): no Euler rates here
    x_c.tail<3>().setZero();
    xd_c.tail<3>().setZero();
    return;
  }
  const Eigen::Vector3d euler_c = nearest(model::eulerZyx(R_WT * R_goal_T_), z_.tail<3>());
  x_c.tail<3>() = euler_c;
  xd_c.tail<3>() = model::eulerZyxRates(euler_c, w_T);
}

void SpatialTaskController::update(const ports::SpatialSensorReadings& r, bool spacecraft_tick,
                                   ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  if (static_cast<int>(r.joint_angle_rad.size()) != nj || static_cast<int>(r.joint_rate_radps.size()) != nj ||
      static_cast<int>(r.wheel_rate_radps.size()) != nw)
    throw std::invalid_argument("spatial task law: readings have the wrong number of joints or wheels");
  measure(r);
  if (!started_) {
    x_in_ = z_.segment<3>(3);
    euler_in_ = z_.tail<3>();
    targets_.base_euler_d = z_.head<3>();
    // The orientation the EE must keep relative to the target in contact: its goal's, in the target's frame now.
    const Eigen::Matrix3d R_goal =
        cfg_.hold_ee_orientation ? rotationOf(r.ee_orientation) : model::rotationZyx(cfg_.ee_goal_euler);
    R_goal_T_ = rotationOf(r.target_orientation).transpose() * R_goal;
    R_b0_ = rotationOf(r.base_orientation);
    R_in_ = rotationOf(r.ee_orientation);
    const Eigen::AngleAxisd turn(R_in_.transpose() * R_goal);  // the path's turn, in the EE's first axes
    phi_ = turn.angle() * turn.axis();
    started_ = true;
  }
  // The free-space path (eq. 57, sign fixed): the EE point and its Euler angles, each angle's span the short way.
  const Scaling sc = quinticScaling(r.t_s, cfg_.path_start_s, cfg_.path_duration_s);
  const Eigen::Vector3d span_x = cfg_.ee_goal_m - x_in_;
  Eigen::Vector3d span_a = Eigen::Vector3d::Zero();
  if (!cfg_.hold_ee_orientation)
    for (int i = 0; i < 3; ++i) span_a(i) = std::remainder(cfg_.ee_goal_euler(i) - euler_in_(i), 2 * M_PI);
  Eigen::Matrix<double, 6, 1> x_d, xd_d, xdd_d;
  // (On the quaternion the angle entries below are unused: quaternionRows fills the attitude rows.)
  x_d << x_in_ + sc.s * span_x, nearest(euler_in_ + sc.s * span_a, z_.tail<3>());
  xd_d << sc.s_dot * span_x, sc.s_dot * span_a;
  xdd_d << sc.s_ddot * span_x, sc.s_ddot * span_a;
  // On the quaternion: the geodesic R_d = R_in Exp(S φ), ω_d = Ṡ R_in φ, ω̇_d = S̈ R_in φ (Exp(S φ) leaves φ as it is).
  Eigen::Matrix3d R_ed = R_in_ * Eigen::AngleAxisd(sc.s * phi_.norm(), phi_.norm() > 0 ? phi_.normalized()
                                                                                      : Eigen::Vector3d::UnitZ())
                                     .toRotationMatrix();
  Eigen::Vector3d w_ed = sc.s_dot * (R_in_ * phi_), wd_ed = sc.s_ddot * (R_in_ * phi_);
  // The measured force (on the target, W; the moment about the EE point is not measured: the point contact is at it)
  // and the blending of eqs. 72–76.
  force_ << model::toVector(r.contact_force_W_N), Eigen::Vector3d::Zero();
  double f_norm = force_.head<3>().norm();
  if (f_norm <= cfg_.contact_threshold_N) {  // noise is not contact (point 7)
    force_.setZero();
    f_norm = 0;
  }
  ImpedanceGains ee = cfg_.free;
  double w2 = 0;
  f_des_.setZero();
  if (cfg_.law == TaskLaw::Ccc) {
    const double w1 = blendFree(f_norm, cfg_.a1);
    w2 = blendContact(f_norm, cfg_.a2);
    ee.m_d = cfg_.free.m_d * w1 + cfg_.contact.m_d * w2;
    ee.k_d = cfg_.free.k_d * w1 + cfg_.contact.k_d * w2;
    ee.k_p = cfg_.free.k_p * w1 + cfg_.contact.k_p * w2;
    if (w2 > 0) {
      Eigen::Matrix<double, 6, 1> x_c, xd_c;
      contactTarget(r, x_c, xd_c);
      x_d = w1 * x_d + w2 * x_c;  // eq. 76
      xd_d = w1 * xd_d + w2 * xd_c;
      // On the quaternion: the orientation w2 of the way from the path's to the contact target's (the geodesic), the
      // angular velocities and accelerations blended as eq. 76 blends rates.
      const Eigen::Matrix3d R_c = rotationOf(r.target_orientation) * R_goal_T_;
      const Eigen::AngleAxisd to_contact(R_ed.transpose() * R_c);
      R_ed = R_ed * Eigen::AngleAxisd(w2 * to_contact.angle(), to_contact.axis()).toRotationMatrix();
      w_ed = w1 * w_ed + w2 * model::toVector(r.target_angular_velocity_W_radps);
      wd_ed = w1 * wd_ed;
      xdd_d = w1 * xdd_d;  // as written: the target's acceleration is not measured (point 17)
      if (cfg_.target_mass_kg > 0) xdd_d.head<3>() += w2 * force_.head<3>() / cfg_.target_mass_kg;
      double f_d = cfg_.desired_force_N;
      if (cfg_.exact_force) f_d *= (cfg_.contact.k_p + cfg_.design_k_e_Npm) / cfg_.design_k_e_Npm;
      f_des_.head<3>() = f_d * w2 * (rotationOf(r.target_orientation) * cfg_.fixture_normal_T);  // eq. 66
    }
  }
  z_d_ << targets_.base_euler_d, x_d;
  z_d_dot_ << Eigen::Vector3d::Zero(), xd_d;
  z_d_ddot_ << Eigen::Vector3d::Zero(), xdd_d;
  if (cfg_.quaternion_attitude) quaternionRows(r, R_ed, w_ed, wd_ed);
  core_.law(data_, z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, cfg_.attitude, ee, force_, f_des_,
            cfg_.law != TaskLaw::Mbpd, cfg_.compensation);
  core_.allocate(data_, spacecraft_tick);
  const Eigen::VectorXd& q_c = core_.qC();
  out.wheel_torque_Nm.resize(static_cast<std::size_t>(nw));
  out.joint_torque_Nm.resize(static_cast<std::size_t>(nj));
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[static_cast<std::size_t>(w)] = q_c(w);
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[static_cast<std::size_t>(j)] = q_c(nw + j);
  targets_.ee_position_d = x_d.head<3>();
  targets_.ee_euler_d = cfg_.quaternion_attitude ? Eigen::Vector3d(model::eulerZyx(R_ed)) : Eigen::Vector3d(x_d.tail<3>());
  targets_.e = core_.e();
  targets_.contact_weight = w2;
  targets_.desired_force_N = f_des_.norm();
}

std::unique_ptr<SpatialTaskController> makeSpatialController(const scenario::Scenario& s) {
  const auto& c = s.controller;
  if (c.law != "mbpd" && c.law != "impedance" && c.law != "ccc")
    throw std::invalid_argument("controller.law: " + c.law +
                                " does not run a spatial system yet: joint_pd, mbpd, impedance and ccc (or none, the "
                                "actuators off) do");
  if (!s.trajectory.has_ee_goal_xyz)
    throw std::invalid_argument("trajectory.ee_goal_xyz_m: a spatial " + c.law +
                                " needs the EE's goal point (m, world)");
  const scenario::System believed = model::believedSystem(s);
  const double k_e = believed.contact.stiffness_Npm, b_e = believed.contact.damping_Nspm;
  SpatialTaskConfig cfg;
  cfg.path_start_s = s.trajectory.start_s;
  cfg.path_duration_s = s.trajectory.duration_s;
  const auto& g = s.trajectory.ee_goal_xyz_m;
  cfg.ee_goal_m = Eigen::Vector3d(g[0], g[1], g[2]);
  cfg.hold_ee_orientation = !s.trajectory.has_ee_goal_rpy;
  const auto& a = s.trajectory.ee_goal_rpy_rad;
  cfg.ee_goal_euler = Eigen::Vector3d(a[0], a[1], a[2]);  // roll, pitch, yaw about W's x, y, z: ZYX [φ, θ, ψ]
  const auto& fp = s.system.spatial.target.fixture_point_m;
  const auto& fn = s.system.spatial.target.fixture_normal;
  cfg.quaternion_attitude = s.controller.spatial_attitude_error != "euler";
  cfg.fixture_point_T = Eigen::Vector3d(fp[0], fp[1], fp[2]);
  cfg.fixture_normal_T = Eigen::Vector3d(fn[0], fn[1], fn[2]);
  static_cast<TaskLawParams&>(cfg) = taskLawParams(s, k_e, b_e, believed.spatial.target.mass_kg);
  return std::make_unique<SpatialTaskController>(model::Model::build(model::describe(believed)), cfg);
}

}  // namespace ccsim::control
