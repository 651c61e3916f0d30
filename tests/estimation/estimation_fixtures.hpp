#pragma once
// Shared by the estimation tests: the paper's scenarios with the kalman estimator, a truth trajectory of the
// controller's OWN model (so the estimator's model is exact and the truth is known), and the steady Kalman
// filter of one axis computed independently of AxisFilter (Riccati recursion, Eigen 3×3), with the ℓ1 norms of
// its error responses to an unmodelled acceleration.
#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/scenario/load.hpp"
#include "model_readings.hpp"

namespace ccsim::estimation::test {

inline scenario::Scenario paperScenario(const std::string& file, std::vector<scenario::Override> extra = {}) {
  std::vector<scenario::Override> o = {{"controller.estimator.type=kalman"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/paper/" + file, o).scenario;
}

// One manipulator tick t_k = k T of the truth.
struct Tick {
  ports::SensorReadings exact;     // the true state's readings at t_k, exact
  ports::ActuatorCommand applied;  // the command held over [t_{k-1}, t_k] (zeros at k = 0)
  model::State state;
  Eigen::VectorXd v_q;             // [v_b, θ̇_b, q̇_rw, q̇]
  Eigen::MatrixXd J_e;             // 3 × nv at t_k
  Eigen::Vector3d v_e = Eigen::Vector3d::Zero();  // J_e v_q: the EE twist
  // The acceleration over [t_{k-1}, t_k] the ZOH prediction misses: Δv/T − a(t_{k-1}+), with a the model's
  // acceleration at t_{k-1} under the held command and force (what the estimator predicts with). Zero at k = 0.
  Eigen::VectorXd b_q;                              // generalized (nv)
  Eigen::Vector3d b_e = Eigen::Vector3d::Zero();    // EE [x, y, θ]
  Eigen::Vector3d b_t = Eigen::Vector3d::Zero();    // target [x, y, θ]
};

// The believed model integrated with RK4 (10 substeps per 1 ms tick), a known smooth torque history held per tick
// (zero-order hold, as the controller's command is), and optionally a known contact force held per tick: on the
// target +F at its contact point, on the EE −F (contact_force_W_N is the force the EE exerts on the target).
class ModelTruth {
 public:
  ModelTruth(const scenario::Scenario& s, bool with_force)
      : believed_(model::believedSystem(s)),
        model_(model::Model::build(model::describe(believed_))),
        data_(model_),
        T_(1.0 / s.controller.manipulator_rate_hz),
        with_force_(with_force) {
    nw_ = model_.nWheels();
    nj_ = model_.nJoints();
    nv_ = model_.nv();
    m_t_ = believed_.target.mass_kg;
    I_t_ = believed_.target.inertia_kgm2;
    c_t_ = Eigen::Vector2d(believed_.target.contact_point_m[0], believed_.target.contact_point_m[1]);
    // y = [x_b, y_b, θ_b, q_rw, q, v_q, x_t, y_t, θ_t, ẋ_t, ẏ_t, θ̇_t]
    y_.setZero(3 + nw_ + nj_ + nv_ + 6);
    y_(0) = believed_.base.position_m[0];
    y_(1) = believed_.base.position_m[1];
    y_(2) = believed_.base.angle_rad;
    for (int j = 0; j < nj_; ++j) y_(3 + nw_ + j) = believed_.arm.initial_angles_rad[static_cast<std::size_t>(j)];
    Eigen::VectorXd v(nv_);
    v.setZero();
    v(0) = 0.002, v(1) = -0.001, v(2) = 0.01;  // base drifting and turning
    for (int w = 0; w < nw_; ++w) v(3 + w) = 1.0 + 0.5 * w;
    const double qd0[] = {0.05, -0.03, 0.02};
    for (int j = 0; j < nj_; ++j) v(3 + nw_ + j) = qd0[j % 3];
    y_.segment(3 + nw_ + nj_, nv_) = v;
    const int t0 = 3 + nw_ + nj_ + nv_;
    y_(t0 + 0) = believed_.target.position_m[0];
    y_(t0 + 1) = believed_.target.position_m[1];
    y_(t0 + 2) = believed_.target.angle_rad;
    y_(t0 + 3) = 0.001, y_(t0 + 4) = -0.0005, y_(t0 + 5) = 0.002;
  }

  const model::Model& model() const { return model_; }
  double T() const { return T_; }

  // Known inputs: smooth sines, different per actuator, of the paper task's size (joint rates up to ~0.1 rad/s).
  double jointTorque(int j, double t) const { return 0.005 / (1 + 0.5 * j) * std::sin(2 * M_PI * (0.5 + 0.3 * j) * t + j); }
  double wheelTorque(int w, double t) const { return 0.0075 * std::sin(2 * M_PI * (0.3 + 0.1 * w) * t + 0.5); }
  Eigen::Vector2d contactForce(double t) const {
    if (!with_force_) return Eigen::Vector2d::Zero();
    return {0.01 * std::sin(2 * M_PI * 0.7 * t), 0.01 + 0.005 * std::cos(2 * M_PI * 0.4 * t)};
  }

  std::vector<Tick> run(int ticks) {
    std::vector<Tick> out;
    out.reserve(static_cast<std::size_t>(ticks));
    ports::ActuatorCommand held;
    held.wheel_torque_Nm.assign(static_cast<std::size_t>(nw_), 0.0);
    held.joint_torque_Nm.assign(static_cast<std::size_t>(nj_), 0.0);
    Eigen::VectorXd a_prev = Eigen::VectorXd::Zero(nv_);
    Eigen::Vector3d a_e_prev = Eigen::Vector3d::Zero(), a_t_prev = Eigen::Vector3d::Zero();
    for (int k = 0; k < ticks; ++k) {
      const double t = k * T_;
      Tick tk;
      tk.state = unpack(y_);
      model::computeDynamics(model_, data_, tk.state);
      tk.v_q = tk.state.velocity(model_);
      tk.J_e = data_.J_e;
      tk.v_e = data_.J_e * tk.v_q;
      const Eigen::Vector2d F = contactForce(t);
      tk.exact = readings(tk.state, t, F);
      tk.applied = held;
      const int t0 = 3 + nw_ + nj_ + nv_;
      const Eigen::Vector3d v_t = y_.segment<3>(t0 + 3);
      tk.b_q.setZero(nv_);
      if (k > 0) {
        const Tick& p = out.back();
        tk.b_q = (tk.v_q - p.v_q) / T_ - a_prev;
        tk.b_e = (tk.v_e - p.v_e) / T_ - a_e_prev;
        tk.b_t = (v_t - Eigen::Vector3d(p.exact.target_velocity_mps[0], p.exact.target_velocity_mps[1],
                                        p.exact.target_rate_radps)) / T_ - a_t_prev;
      }
      // The command for [t_k, t_{k+1}] and the accelerations at t_k+ the estimator will predict with.
      for (int w = 0; w < nw_; ++w) held.wheel_torque_Nm[static_cast<std::size_t>(w)] = wheelTorque(w, t);
      for (int j = 0; j < nj_; ++j) held.joint_torque_Nm[static_cast<std::size_t>(j)] = jointTorque(j, t);
      a_prev = accel(tk.state, held, F);
      a_e_prev = data_.J_e * a_prev + data_.Jdot_e_v;
      a_t_prev = targetAccel(y_(t0 + 2), F);
      out.push_back(std::move(tk));
      const int sub = 10;
      const double h = T_ / sub;
      for (int i = 0; i < sub; ++i) {
        const Eigen::VectorXd k1 = deriv(y_, held, F);
        const Eigen::VectorXd k2 = deriv(y_ + 0.5 * h * k1, held, F);
        const Eigen::VectorXd k3 = deriv(y_ + 0.5 * h * k2, held, F);
        const Eigen::VectorXd k4 = deriv(y_ + h * k3, held, F);
        y_ += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    }
    return out;
  }

 private:
  model::State unpack(const Eigen::VectorXd& y) const {
    const Eigen::VectorXd zw = Eigen::VectorXd::Zero(nw_), zj = Eigen::VectorXd::Zero(nj_);
    model::State s = model::State::planar(y(0), y(1), y(2), 0, 0, 0, y.segment(3, nw_), zw, y.segment(3 + nw_, nj_), zj);
    s.setVelocity(model_, y.segment(3 + nw_ + nj_, nv_));
    return s;
  }
  Eigen::VectorXd accel(const model::State& s, const ports::ActuatorCommand& c, const Eigen::Vector2d& F) {
    model::computeDynamics(model_, data_, s);
    const Eigen::VectorXd tau_rw = Eigen::Map<const Eigen::VectorXd>(c.wheel_torque_Nm.data(), nw_);
    const Eigen::VectorXd tau = Eigen::Map<const Eigen::VectorXd>(c.joint_torque_Nm.data(), nj_);
    const Eigen::VectorXd F_on_ee = Eigen::Vector3d(-F.x(), -F.y(), 0);
    return model::forwardDynamics(model_, data_, s, tau_rw, tau, F_on_ee);
  }
  Eigen::Vector3d targetAccel(double theta_t, const Eigen::Vector2d& F) const {
    const double c = std::cos(theta_t), sn = std::sin(theta_t);
    const Eigen::Vector2d r(c * c_t_.x() - sn * c_t_.y(), sn * c_t_.x() + c * c_t_.y());
    return {F.x() / m_t_, F.y() / m_t_, (r.x() * F.y() - r.y() * F.x()) / I_t_};
  }
  Eigen::VectorXd deriv(const Eigen::VectorXd& y, const ports::ActuatorCommand& c, const Eigen::Vector2d& F) {
    const model::State s = unpack(y);
    Eigen::VectorXd dy(y.size());
    const int t0 = 3 + nw_ + nj_ + nv_;
    dy.head(3 + nw_ + nj_) = y.segment(3 + nw_ + nj_, nv_);  // planar: the coordinates' rates are v_q
    dy.segment(3 + nw_ + nj_, nv_) = accel(s, c, F);
    dy.segment<3>(t0) = y.segment<3>(t0 + 3);
    dy.segment<3>(t0 + 3) = targetAccel(y(t0 + 2), F);
    return dy;
  }
  ports::SensorReadings readings(const model::State& s, double t, const Eigen::Vector2d& F) const {
    // data_ holds computeDynamics at s.
    ports::SensorReadings r;
    const int t0 = 3 + nw_ + nj_ + nv_;
    r.t_s = t;
    r.base_position_m = {y_(0), y_(1)};
    r.base_angle_rad = y_(2);
    ccsim::test::readChaser(s, data_, r);
    r.target_position_m = {y_(t0), y_(t0 + 1)};
    r.target_angle_rad = y_(t0 + 2);
    r.target_velocity_mps = {y_(t0 + 3), y_(t0 + 4)};
    r.target_rate_radps = y_(t0 + 5);
    r.contact_force_W_N = {F.x(), F.y()};
    r.contact_force_N = F.norm();
    return r;
  }

  scenario::System believed_;
  model::Model model_;
  model::Data data_;
  double T_;
  bool with_force_;
  int nw_ = 0, nj_ = 0, nv_ = 0;
  double m_t_ = 0, I_t_ = 0;
  Eigen::Vector2d c_t_;
  Eigen::VectorXd y_;
};

// One axis's steady Kalman filter, computed here and not by AxisFilter: state [p, v, d] with F = [1 T T²/2; 0 1 T;
// 0 0 1], white acceleration of density q on [p, v], a random walk of density q_d on d, and per step the scalar
// measurements `rows` (0: p, 1: v) with variances `r`, applied one after the other. The Riccati recursion is
// iterated to its fixed point; then the error e = x − x̂ (posterior) obeys e_{k+1} = A e_k + g b_k for an
// unmodelled acceleration b_k (the truth gets b T²/2, b T that the prediction lacks), and the ℓ1 norms of the
// impulse responses from b to e_p and e_v bound the steady errors: |e| ≤ ‖h‖₁ max|b|.
struct SteadyAxis {
  Eigen::Matrix3d P;  // posterior covariance
  Eigen::Matrix3d A;  // posterior error transition
  Eigen::Vector3d g;  // posterior error per unit b
  double l1_p = 0, l1_v = 0;
};

inline SteadyAxis steadyAxis(double T, double q, double q_d, const std::vector<int>& rows, const std::vector<double>& r,
                             int steps = 60000) {
  Eigen::Matrix3d F;
  F << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Q(0, 0) = q * T * T * T / 3;
  Q(0, 1) = Q(1, 0) = q * T * T / 2;
  Q(1, 1) = q * T;
  Q(2, 2) = q_d * T;
  SteadyAxis s;
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  P(0, 0) = P(1, 1) = r[0];
  Eigen::Matrix3d U = Eigen::Matrix3d::Identity();
  for (int i = 0; i < steps; ++i) {
    P = F * P * F.transpose() + Q;
    U.setIdentity();
    for (std::size_t m = 0; m < rows.size(); ++m) {
      const int row = rows[m];
      const Eigen::Vector3d k = P.col(row) / (P(row, row) + r[m]);
      Eigen::Matrix3d I_kh = Eigen::Matrix3d::Identity();
      I_kh.col(row) -= k;
      P = I_kh * P * I_kh.transpose() + r[m] * k * k.transpose();  // Joseph form
      U = I_kh * U;
    }
  }
  s.P = P;
  s.A = U * F;
  s.g = U * Eigen::Vector3d(T * T / 2, T, 0);
  Eigen::Vector3d h = s.g;
  for (int i = 0; i < steps; ++i) {
    s.l1_p += std::abs(h(0));
    s.l1_v += std::abs(h(1));
    h = s.A * h;
  }
  return s;
}

}  // namespace ccsim::estimation::test
