#include "ccsim/control/spatial_joint_pd.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ccsim/control/trajectory.hpp"
#include "ccsim/model/arrays.hpp"
#include "ccsim/model/from_scenario.hpp"

namespace ccsim::control {

SpatialJointPd::SpatialJointPd(const model::Model& model, SpatialJointPdConfig config) : cfg_(std::move(config)) {
  if (model.dimension() != model::Dimension::Spatial) throw std::invalid_argument("spatial joint_pd: the model is not spatial");
  const int n = model.nJoints(), w = model.nWheels(), nb = model.nBase();
  if (cfg_.q_goal.size() != n || cfg_.q_initial.size() != n)
    throw std::invalid_argument("trajectory.joint_goal_deg: a spatial joint_pd needs one angle a joint (" +
                                std::to_string(n) + ")");
  // The gain inertias at the initial configuration, from the believed model's joint-space mass matrix.
  model::Data data(model);
  model::State st;
  st.q_WB = cfg_.base_initial;
  st.q_rw.setZero(w);
  st.qd_rw.setZero(w);
  st.q = cfg_.q_initial;
  st.qd.setZero(n);
  model::computeDynamics(model, data, st);
  const int joints0 = nb + w;  // v_q = [v_b, ω_b, q̇_rw, q̇]
  J_.resize(n);
  for (int i = 0; i < n; ++i) J_(i) = data.M_q(joints0 + i, joints0 + i);
  // The inertia the base shows to the wheels' torques, about the system's CoM: the arm locked (its joints held), the
  // wheels free to spin (their coordinates eliminated: M_bb − M_bw M_ww⁻¹ M_wb, which takes each wheel's spin inertia
  // J_s a aᵀ out), then the base's rotational block less what its linear part carries (the Schur complement).
  Eigen::Matrix<double, 6, 6> M_b = data.M_q.topLeftCorner<6, 6>();
  if (w > 0) {
    const Eigen::MatrixXd M_bw = data.M_q.block(0, nb, 6, w), M_ww = data.M_q.block(nb, nb, w, w);
    M_b -= M_bw * M_ww.ldlt().solve(M_bw.transpose());
  }
  const Eigen::Matrix3d M_vv = M_b.topLeftCorner<3, 3>(), M_vw = M_b.topRightCorner<3, 3>();
  J_b_ = M_b.bottomRightCorner<3, 3>() - M_vw.transpose() * M_vv.inverse() * M_vw;
  // The wheels' axes in the base frame, and their minimum-norm inverse A⁺ = Aᵀ (A Aᵀ)⁻¹.
  Eigen::MatrixXd A(3, w);
  for (int k = 0; k < w; ++k) A.col(k) = model.description().wheels[static_cast<std::size_t>(k)].axis_B.normalized();
  const Eigen::Matrix3d AAt = A * A.transpose();
  // The validation's test too (build_checks.cpp): the smallest eigenvalue of A Aᵀ against 1e-9 of its norm.
  if (w == 0 || Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(AAt).eigenvalues()(0) < 1e-9 * AAt.norm())
    throw std::invalid_argument("system.spatial.wheels: their axes span fewer than three directions: a spatial "
                                "joint_pd cannot hold the base's attitude");
  allocation_B_ = A.transpose() * AAt.inverse();
  q_start_.setZero(n);
  wheel_torque_.setZero(w);
  targets_.q_d.setZero(n);
}

void SpatialJointPd::update(const ports::SpatialSensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out) {
  const Eigen::Index n = J_.size();
  if (static_cast<Eigen::Index>(r.joint_angle_rad.size()) != n || static_cast<Eigen::Index>(r.joint_rate_radps.size()) != n ||
      static_cast<Eigen::Index>(r.wheel_rate_radps.size()) != wheel_torque_.size())
    throw std::invalid_argument("spatial joint_pd: readings have the wrong number of joints or wheels");
  const Eigen::Quaterniond q_b = model::toQuaternion(r.base_orientation).normalized();
  if (!started_) {  // the path from the measured configuration, the attitude held as first measured
    for (Eigen::Index i = 0; i < n; ++i) q_start_(i) = r.joint_angle_rad[static_cast<std::size_t>(i)];
    held_ = q_b;
    started_ = true;
  }
  const Scaling sc = quinticScaling(r.t_s, cfg_.path_start_s, cfg_.path_duration_s);
  out.joint_torque_Nm.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double span = cfg_.q_goal(i) - q_start_(i);
    const double q_d = q_start_(i) + sc.s * span, qd_d = sc.s_dot * span, qdd_d = sc.s_ddot * span;
    targets_.q_d(i) = q_d;
    out.joint_torque_Nm[k] = J_(i) * (qdd_d + 2 * cfg_.zeta * cfg_.wn * (qd_d - r.joint_rate_radps[k]) +
                                      cfg_.wn * cfg_.wn * (q_d - r.joint_angle_rad[k]));
  }
  // The attitude error, the short way round (w ≥ 0), as a rotation vector in W.
  Eigen::Quaterniond dq = q_b * held_.conjugate();
  if (dq.w() < 0) dq.coeffs() = -dq.coeffs();
  const Eigen::AngleAxisd aa(dq);
  targets_.e_base = aa.angle() * aa.axis();
  if (spacecraft_tick) {
    const Eigen::Matrix3d R = q_b.toRotationMatrix();
    const Eigen::Vector3d w_W = R * model::toVector(r.base_rate_B_radps);
    const Eigen::Vector3d wanted = J_b_ * (cfg_.wn_b * cfg_.wn_b * targets_.e_base + 2 * cfg_.zeta_b * cfg_.wn_b * w_W);
    wheel_torque_.noalias() = allocation_B_ * (R.transpose() * wanted);  // A_W⁺ = A_B⁺ Rᵀ
  }
  out.wheel_torque_Nm.resize(static_cast<std::size_t>(wheel_torque_.size()));
  for (Eigen::Index k = 0; k < wheel_torque_.size(); ++k) out.wheel_torque_Nm[static_cast<std::size_t>(k)] = wheel_torque_(k);
}

std::unique_ptr<SpatialJointPd> makeSpatialJointPd(const scenario::Scenario& s) {
  const auto& sp = s.system.spatial;
  const std::size_t n = sp.links.size();
  if (s.trajectory.joint_goal_rad.size() != n)
    throw std::invalid_argument("trajectory.joint_goal_deg: a spatial joint_pd needs one angle a joint (" +
                                std::to_string(n) + "), " + std::to_string(s.trajectory.joint_goal_rad.size()) +
                                " given");
  const scenario::System believed = model::believedSystem(s);
  SpatialJointPdConfig cfg;
  cfg.path_start_s = s.trajectory.start_s;
  cfg.path_duration_s = s.trajectory.duration_s;
  cfg.q_goal = Eigen::Map<const Eigen::VectorXd>(s.trajectory.joint_goal_rad.data(), static_cast<Eigen::Index>(n));
  cfg.q_initial.setZero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n && i < sp.initial.joint_angles_rad.size(); ++i)
    cfg.q_initial(static_cast<Eigen::Index>(i)) = sp.initial.joint_angles_rad[i];
  const auto& rpy = sp.initial.base_rpy_rad;
  cfg.base_initial = Eigen::Quaterniond(model::rotationZyx(Eigen::Vector3d(rpy[0], rpy[1], rpy[2])));
  cfg.wn = s.controller.joint_pd.natural_frequency_radps;
  cfg.zeta = s.controller.joint_pd.damping_ratio;
  cfg.wn_b = s.controller.attitude.natural_frequency_radps;
  cfg.zeta_b = s.controller.attitude.damping_ratio;
  return std::make_unique<SpatialJointPd>(model::Model::build(model::describe(believed)), cfg);
}

}  // namespace ccsim::control
