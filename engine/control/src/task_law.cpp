#include "ccsim/control/task_law.hpp"

#include <cmath>
#include <stdexcept>

#include "ccsim/control/trajectory.hpp"
#include "ccsim/model/from_scenario.hpp"

namespace ccsim::control {

TaskSpaceController::TaskSpaceController(model::Model model, TaskLawConfig config, std::string name)
    : model_(std::move(model)),
      data_(model_),
      cfg_(std::move(config)),
      name_(std::move(name)),
      core_(model_) {
  if (model_.dimension() != model::Dimension::Planar)
    throw std::invalid_argument(name_ + ": the task-space laws are wired for planar systems so far");
  const int nz = model_.nControlled(), nt = model_.nTask();
  if (cfg_.ee_goal.size() != nt) throw std::invalid_argument(name_ + ": EE goal has the wrong size");
  for (Eigen::VectorXd* v : {&z_, &z_dot_, &z_d_, &z_d_dot_, &z_d_ddot_}) v->setZero(nz);
  force_.setZero(nt);
  f_des_.setZero(nt);
  v_q_.setZero(model_.nv());
  state_.q_rw.setZero(model_.nWheels());
  state_.qd_rw.setZero(model_.nWheels());
  state_.q.setZero(model_.nJoints());
  state_.qd.setZero(model_.nJoints());
  targets_.ee_pose.assign(nt, 0.0);
  targets_.ee_error.assign(nt, 0.0);
}

void TaskSpaceController::update(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const int nw = model_.nWheels(), nj = model_.nJoints();
  if (static_cast<int>(r.joint_angle_rad.size()) != nj || static_cast<int>(r.wheel_rate_radps.size()) != nw)
    throw std::invalid_argument(name_ + ": readings have the wrong number of joints or wheels");

  // The controller's estimate of the state, from sensors only (docs/control.md: sensor model per input).
  state_.setPlanar(r.base_position_m[0], r.base_position_m[1], r.base_angle_rad, r.base_velocity_mps[0],
                   r.base_velocity_mps[1], r.base_rate_radps, r.wheel_rate_radps, r.joint_angle_rad, r.joint_rate_radps);
  model::computeReduced(model_, data_, state_);

  // z = [θ_b, r_e, θ_e] (eq. 46): attitude sensor and camera; ż from the model (E* = 1 in the plane).
  if (!started_) {
    x_in_ = Eigen::Vector3d(r.ee_position_m[0], r.ee_position_m[1], r.ee_angle_rad);
    theta_b_d_ = r.base_angle_rad;
    started_ = true;
  }
  z_ << r.base_angle_rad, r.ee_position_m[0], r.ee_position_m[1], r.ee_angle_rad;
  z_dot_(0) = r.base_rate_radps;
  v_q_ << r.base_velocity_mps[0], r.base_velocity_mps[1], r.base_rate_radps, state_.qd_rw, state_.qd;
  z_dot_.tail(3).noalias() = data_.J_e * v_q_;

  // Free-space path, eq. 57 with the sign fixed.
  const Scaling sc = quinticScaling(r.t_s, cfg_.path_start_s, cfg_.path_duration_s);
  const Eigen::Vector3d span = cfg_.ee_goal - x_in_;
  Eigen::Vector3d x_f = x_in_ + sc.s * span, xd_f = sc.s_dot * span, xdd_f = sc.s_ddot * span;
  // Keep the angle error on the short way round.
  x_f(2) = z_(3) + std::remainder(x_f(2) - z_(3), 2 * M_PI);

  // Measured contact force (on the target, W) and the blending of eqs. 72–76.
  force_ << r.contact_force_W_N[0], r.contact_force_W_N[1], 0.0;
  double f_norm = force_.norm();
  if (f_norm <= cfg_.contact_threshold_N) {  // noise is not contact (point 7)
    force_.setZero();
    f_norm = 0;
  }
  double w1 = 1, w2 = 0;
  ImpedanceGains ee = cfg_.free;
  Eigen::Vector3d x_d = x_f, xd_d = xd_f, xdd_d = xdd_f;
  f_des_.setZero();
  if (cfg_.law == TaskLaw::Ccc) {
    w1 = blendFree(f_norm, cfg_.a1);
    w2 = blendContact(f_norm, cfg_.a2);
    ee.m_d = cfg_.free.m_d * w1 + cfg_.contact.m_d * w2;
    ee.k_d = cfg_.free.k_d * w1 + cfg_.contact.k_d * w2;
    ee.k_p = cfg_.free.k_p * w1 + cfg_.contact.k_p * w2;
    if (w2 > 0) {
      // x_e,d^c = x_t (eq. 63): the target's contact point and the EE's approach angle relative to it.
      const double c = std::cos(r.target_angle_rad), s = std::sin(r.target_angle_rad);
      const Eigen::Vector2d p = cfg_.contact_point_T, n_T = cfg_.contact_normal_T;
      const Eigen::Vector3d x_c(r.target_position_m[0] + c * p.x() - s * p.y(),
                                r.target_position_m[1] + s * p.x() + c * p.y(),
                                r.target_angle_rad + cfg_.contact_angle_offset_rad);
      Eigen::Vector3d x_cw = x_c;
      x_cw(2) = z_(3) + std::remainder(x_c(2) - z_(3), 2 * M_PI);
      const Eigen::Vector3d xd_c(r.target_velocity_mps[0], r.target_velocity_mps[1], r.target_rate_radps);
      x_d = w1 * x_f + w2 * x_cw;  // eq. 76
      xd_d = w1 * xd_f + w2 * xd_c;
      xdd_d = w1 * xdd_f;          // as written: the target's acceleration is not measured (point 17)
      if (cfg_.target_mass_kg > 0) xdd_d += w2 * force_ / cfg_.target_mass_kg;  // the push accelerates it
      const Eigen::Vector3d n(c * n_T.x() - s * n_T.y(), s * n_T.x() + c * n_T.y(), 0.0);
      double f_d = cfg_.desired_force_N;
      if (cfg_.exact_force) f_d *= (cfg_.contact.k_p + cfg_.design_k_e_Npm) / cfg_.design_k_e_Npm;
      f_des_ = f_d * w2 * n;       // eq. 66 (w2 is ‖F‖ / (‖F‖ + a2))
    }
  }

  // e, ė (eq. 45), u (eqs. 40, 82, 86), Q_contr (eq. 38) and the allocation (eq. 51): the generic core.
  z_d_ << theta_b_d_, x_d;
  z_d_dot_ << 0, xd_d;
  z_d_ddot_ << 0, xdd_d;
  const bool uses_force = cfg_.law != TaskLaw::Mbpd;
  core_.law(data_, z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, cfg_.attitude, ee, force_, f_des_, uses_force,
            cfg_.compensation);
  core_.allocate(data_, spacecraft_tick);
  const Eigen::VectorXd& q_c = core_.qC();
  out.wheel_torque_Nm.resize(nw);
  out.joint_torque_Nm.resize(nj);
  for (int w = 0; w < nw; ++w) out.wheel_torque_Nm[w] = q_c[w];
  for (int j = 0; j < nj; ++j) out.joint_torque_Nm[j] = q_c[nw + j];

  targets_.base_angle_rad = theta_b_d_;
  for (int i = 0; i < 3; ++i) {
    targets_.ee_pose[i] = x_d(i);
    targets_.ee_error[i] = core_.e()(1 + i);
  }
  targets_.contact_weight = w2;
  targets_.desired_force_N = f_des_.norm();
}

}  // namespace ccsim::control

namespace ccsim::control {

TaskLawParams taskLawParams(const scenario::Scenario& s, double k_e, double b_e, double target_mass_kg) {
  const auto& c = s.controller;
  TaskLawParams p;
  p.design_k_e_Npm = k_e;
  if (c.law == "mbpd") {  // eqs. 83–84: the same unit-mass PD on every controlled coordinate
    p.law = TaskLaw::Mbpd;
    p.attitude = p.free = pdGains(c.mbpd.damping_ratio, c.mbpd.natural_frequency_radps);
  } else if (c.law == "impedance") {  // eqs. 87–90: M_d = m_d I, on the attitude row too
    p.law = TaskLaw::Impedance;
    p.attitude = p.free = contactGains(c.impedance.damping_ratio, c.impedance.natural_frequency_radps, k_e, b_e,
                                       c.impedance_mass_factor);
  } else if (c.law == "ccc") {
    p.law = TaskLaw::Ccc;
    p.attitude = pdGains(c.attitude.damping_ratio, c.attitude.natural_frequency_radps);
    p.free = freeSpaceGains(c.ccc.free_space.damping_ratio, c.ccc.free_space.natural_frequency_radps,
                            c.ccc.free_space_mass_kg);
    p.contact = contactGains(c.ccc.contact.damping_ratio, c.ccc.contact.natural_frequency_radps, k_e, b_e,
                             c.ccc.contact_mass_factor);
    p.desired_force_N = c.ccc.desired_force_N;
    p.a1 = c.ccc.a1;
    p.a2 = c.ccc.a2;
    p.contact_threshold_N = c.ccc.contact_threshold_N;
    p.exact_force = c.ccc.exact_force;
    if (c.ccc.target_acceleration == "from_force") p.target_mass_kg = target_mass_kg;
    p.compensation = c.ccc.force_compensation == "literal" ? ForceCompensation::Literal
                     : c.ccc.force_compensation == "none"  ? ForceCompensation::None
                                                           : ForceCompensation::Cancel;
  } else {
    throw std::invalid_argument("not a task-space law: '" + c.law + "'");
  }
  return p;
}

std::unique_ptr<Controller> makeTaskSpaceController(const scenario::Scenario& s) {
  const auto& c = s.controller;
  const scenario::System believed = model::believedSystem(s);
  const double k_e = believed.contact.stiffness_Npm, b_e = believed.contact.damping_Nspm;
  TaskLawConfig cfg;
  cfg.path_start_s = s.trajectory.start_s;
  cfg.path_duration_s = s.trajectory.duration_s;
  cfg.ee_goal = Eigen::Vector3d(s.trajectory.ee_goal_m[0], s.trajectory.ee_goal_m[1], s.trajectory.ee_goal_angle_rad);
  cfg.contact_point_T = Eigen::Vector2d(s.system.target.contact_point_m[0], s.system.target.contact_point_m[1]);
  cfg.contact_normal_T = Eigen::Vector2d(s.system.target.contact_normal[0], s.system.target.contact_normal[1]);
  cfg.contact_angle_offset_rad = s.trajectory.ee_goal_angle_rad - s.system.target.angle_rad;
  static_cast<TaskLawParams&>(cfg) = taskLawParams(s, k_e, b_e, believed.target.mass_kg);
  // The impedance law feeds the force back with the eq. 38 compensation as well (eq. 85).
  return std::make_unique<TaskSpaceController>(model::Model::build(model::describe(believed)), cfg, c.law);
}

}  // namespace ccsim::control
