// The state: its planar form and its velocity in the model coordinates.
#include "detail.hpp"

namespace ccsim::model {

State State::planar(double x, double y, double theta, double vx, double vy, double omega, const VectorXd& q_rw,
                    const VectorXd& qd_rw, const VectorXd& q, const VectorXd& qd) {
  State s;
  s.p_WB = Vector3d(x, y, 0);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vector3d::UnitZ()));
  s.v_WB = Vector3d(vx, vy, 0);
  s.omega_W = Vector3d(0, 0, omega);
  s.q_rw = q_rw;
  s.qd_rw = qd_rw;
  s.q = q;
  s.qd = qd;
  return s;
}

namespace {
// The wheel rates and the joint angles and rates of a state, from a reading's vectors (sized as the state's).
void setJoints(State& x, const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
               const std::vector<double>& joint_rates) {
  for (Eigen::Index j = 0; j < x.q.size(); ++j) {
    x.q[j] = joint_angles[static_cast<std::size_t>(j)];
    x.qd[j] = joint_rates[static_cast<std::size_t>(j)];
  }
  for (Eigen::Index w = 0; w < x.qd_rw.size(); ++w) x.qd_rw[w] = wheel_rates[static_cast<std::size_t>(w)];
}
}  // namespace

void State::setPlanar(double x, double y, double theta, double vx, double vy, double omega,
                      const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
                      const std::vector<double>& joint_rates) {
  setJoints(*this, wheel_rates, joint_angles, joint_rates);
  p_WB = Vector3d(x, y, 0);
  q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vector3d::UnitZ()));
  v_WB = Vector3d(vx, vy, 0);
  omega_W = Vector3d(0, 0, omega);
}

void State::setSpatial(const std::array<double, 3>& p_W, const std::array<double, 4>& q_wxyz,
                       const std::array<double, 3>& v_W, const std::array<double, 3>& omega_B,
                       const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
                       const std::vector<double>& joint_rates) {
  setJoints(*this, wheel_rates, joint_angles, joint_rates);
  p_WB = Vector3d(p_W[0], p_W[1], p_W[2]);
  q_WB = Eigen::Quaterniond(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]).normalized();
  v_WB = Vector3d(v_W[0], v_W[1], v_W[2]);
  omega_W = q_WB * Vector3d(omega_B[0], omega_B[1], omega_B[2]);
}

VectorXd State::velocity(const Model& m) const {
  VectorXd v(m.nv());
  if (m.dimension() == Dimension::Planar) {
    v.head<3>() << v_WB.x(), v_WB.y(), omega_W.z();
  } else {
    v.head<3>() = v_WB;
    v.segment<3>(3) = omega_W;
  }
  v.segment(m.nBase(), m.nWheels()) = qd_rw;
  v.tail(m.nJoints()) = qd;
  return v;
}

void State::setVelocity(const Model& m, const VectorXd& v_q) {
  if (v_q.size() != m.nv()) throw std::invalid_argument("State::setVelocity: v_q has the wrong size");
  if (m.dimension() == Dimension::Planar) {
    v_WB = Vector3d(v_q(0), v_q(1), 0);
    omega_W = Vector3d(0, 0, v_q(2));
  } else {
    v_WB = v_q.head<3>();
    omega_W = v_q.segment<3>(3);
  }
  qd_rw = v_q.segment(m.nBase(), m.nWheels());
  qd = v_q.tail(m.nJoints());
}

}  // namespace ccsim::model
