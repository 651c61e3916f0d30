#pragma once
// The controller's own rigid-body model as the plant (no Bullet, no sampling unless asked for): the model's
// planar forward dynamics integrated with RK4, the law evaluated at every RK4 stage (continuous feedback) or its
// command held over the step (a sampled controller's zero-order hold). The EE meets a face of normal +y with the
// paper's spring-damper contact, F = max(0, k_e δ + b_e δ̇) for a penetration δ > 0, never pulling; the force
// acts on the EE through J_eᵀ. The face belongs to a fixed wall (Wall) or to a free rigid body (FreeTarget) of
// mass m_t moving along y, pushed by the equal and opposite force and integrated in the same RK4 state.
// Used by ccc_model_plant_test.cpp and capture_model_plant_test.cpp.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ccsim/control/controller.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "model_readings.hpp"

namespace ccsim::modelplant {

// A fixed wall y = y_m (normal +y) with the paper's spring-damper contact, never pulling.
struct Wall {
  bool present = false;
  double y_m = 0, k_e = 1e6, b_e = 100;
};

// A free target: a rigid body of mass mass_kg translating along world y (its angle stays 0: the contact force is
// along the normal through the contact point, which lies on the CoM's y axis when contact_point_m.x() = 0; the
// EE's small offset along the face is neglected). Its face is at position_m.y() + contact_point_m.y().
struct FreeTarget {
  double mass_kg = 16.7;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();       // CoM, world
  double velocity_mps = 0;                                    // along y
  Eigen::Vector2d contact_point_m = Eigen::Vector2d::Zero();  // the face's contact point, target frame (angle 0)
  double k_e = 1e6, b_e = 100;
  bool report_acceleration = true;  // the readings carry target_acceleration_mps2 = F / m_t (an estimator's)
};

class ModelPlant {
 public:
  ModelPlant(const scenario::Scenario& s, Wall wall)
      : model_(model::Model::build(model::describe(s.system))), data_(model_) {
    present_ = wall.present;
    k_e_ = wall.k_e;
    b_e_ = wall.b_e;
    p_t_ = Eigen::Vector2d(0.0, wall.y_m);
    initialState(s);
  }
  ModelPlant(const scenario::Scenario& s, const FreeTarget& target)
      : model_(model::Model::build(model::describe(s.system))), data_(model_) {
    present_ = true;
    free_ = true;
    k_e_ = target.k_e;
    b_e_ = target.b_e;
    m_t_ = target.mass_kg;
    p_t_ = target.position_m;
    v_t_ = target.velocity_mps;
    c_t_ = target.contact_point_m;
    report_accel_ = target.report_acceleration;
    initialState(s);
  }

  model::State& state() { return state_; }
  const model::Model& model() const { return model_; }
  double force() const { return force_N_; }
  // The target's CoM y and velocity (free target; the wall's y and 0 otherwise), and the face's y.
  double targetY() const { return p_t_.y(); }
  double targetVelocity() const { return v_t_; }
  double faceY() const { return p_t_.y() + c_t_.y(); }
  // The first time a reading with a contact force went to the law (an RK4 stage's time, or a sample's); -1: none.
  double firstForceReadS() const { return first_force_read_s_; }
  // The EE's penetration past the face and its rate, at the current state.
  double penetration() {
    model::computeDynamics(model_, data_, state_);
    return data_.p_WE.y() - faceY();
  }
  double penetrationRate() {
    model::computeDynamics(model_, data_, state_);
    return (data_.J_e * state_.velocity(model_))(1) - v_t_;
  }

  // Readings of the exact state (ideal sensors) and the contact force for this state.
  ports::SensorReadings read(const model::State& s, double t) { return readAt(s, p_t_.y(), v_t_, t); }
  // The readings of the current state for a sampled law (recorded for firstForceReadS()).
  ports::SensorReadings sample(double t) {
    ports::SensorReadings r = read(state_, t);
    if (r.contact_force_N > 0 && first_force_read_s_ < 0) first_force_read_s_ = t;
    return r;
  }

  // One RK4 step of the closed loop: the law at every stage (continuous control), or, with `held`, the given
  // command held over the step (a sampled controller's zero-order hold). With `held_force_N` as well, the EE
  // feels that contact force over the step instead of the wall's current one (an experiment: the force the
  // held command cancels is then exactly the force acting). A free target always feels the current force.
  void step(control::Controller& c, double t, double dt, const ports::ActuatorCommand* held = nullptr,
            const double* held_force_N = nullptr) {
    const int nv = model_.nv();
    const int ny = 2 * nv + (free_ ? 2 : 0);
    auto deriv = [&](const model::State& s, double y_t, double v_t, double ts) {
      const ports::SensorReadings r = readAt(s, y_t, v_t, ts);
      ports::ActuatorCommand cmd;
      if (held != nullptr) {
        cmd = *held;
      } else {
        if (r.contact_force_N > 0 && first_force_read_s_ < 0) first_force_read_s_ = ts;
        c.update(r, true, cmd);
      }
      Eigen::VectorXd tau_rw = Eigen::Map<const Eigen::VectorXd>(cmd.wheel_torque_Nm.data(),
                                                                 static_cast<Eigen::Index>(cmd.wheel_torque_Nm.size()));
      Eigen::VectorXd tau = Eigen::Map<const Eigen::VectorXd>(cmd.joint_torque_Nm.data(),
                                                              static_cast<Eigen::Index>(cmd.joint_torque_Nm.size()));
      Eigen::VectorXd F_on_ee = Eigen::VectorXd::Zero(3);
      F_on_ee(1) = -(held_force_N != nullptr ? *held_force_N : r.contact_force_W_N[1]);  // the face pushes back
      model::computeDynamics(model_, data_, s);
      Eigen::VectorXd acc = model::forwardDynamics(model_, data_, s, tau_rw, tau, F_on_ee);
      Eigen::VectorXd dy(ny);
      dy.head(2 * nv) << s.velocity(model_), acc;
      if (free_) dy.tail(2) << v_t, r.contact_force_W_N[1] / m_t_;  // the EE pushes the target
      return dy;
    };
    auto pack = [&](const model::State& s) {
      Eigen::VectorXd y(ny);
      y.head(2 * nv) << s.p_WB.x(), s.p_WB.y(), 2 * std::atan2(s.q_WB.z(), s.q_WB.w()), s.q_rw, s.q,
          s.velocity(model_);
      if (free_) y.tail(2) << p_t_.y(), v_t_;
      return y;
    };
    auto unpack = [&](const Eigen::VectorXd& y) {
      model::State s = state_;
      const int nw = model_.nWheels(), nj = model_.nJoints();
      s.p_WB = Eigen::Vector3d(y(0), y(1), 0);
      s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(y(2), Eigen::Vector3d::UnitZ()));
      s.q_rw = y.segment(3, nw);
      s.q = y.segment(3 + nw, nj);
      s.setVelocity(model_, y.segment(nv, nv));
      return s;
    };
    auto yT = [&](const Eigen::VectorXd& y) { return free_ ? y(2 * nv) : p_t_.y(); };
    auto vT = [&](const Eigen::VectorXd& y) { return free_ ? y(2 * nv + 1) : 0.0; };
    const Eigen::VectorXd y0 = pack(state_);
    const Eigen::VectorXd k1 = deriv(state_, yT(y0), vT(y0), t);
    const Eigen::VectorXd y1 = y0 + 0.5 * dt * k1;
    const Eigen::VectorXd k2 = deriv(unpack(y1), yT(y1), vT(y1), t + 0.5 * dt);
    const Eigen::VectorXd y2 = y0 + 0.5 * dt * k2;
    const Eigen::VectorXd k3 = deriv(unpack(y2), yT(y2), vT(y2), t + 0.5 * dt);
    const Eigen::VectorXd y3 = y0 + dt * k3;
    const Eigen::VectorXd k4 = deriv(unpack(y3), yT(y3), vT(y3), t + dt);
    const Eigen::VectorXd y = y0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    state_ = unpack(y);
    if (free_) {
      p_t_.y() = y(2 * nv);
      v_t_ = y(2 * nv + 1);
    }
    force_N_ = read(state_, t + dt).contact_force_N;
  }

 private:
  void initialState(const scenario::Scenario& s) {
    const int nw = model_.nWheels(), nj = model_.nJoints();
    Eigen::VectorXd q(nj), qd = Eigen::VectorXd::Zero(nj), z = Eigen::VectorXd::Zero(nw);
    for (int j = 0; j < nj; ++j) q[j] = s.system.arm.initial_angles_rad[j];
    state_ = model::State::planar(s.system.base.position_m[0], s.system.base.position_m[1], s.system.base.angle_rad,
                                  0, 0, 0, z, z, q, qd);
  }

  // Readings with the target's CoM at (x, y_t) moving at v_t along y.
  ports::SensorReadings readAt(const model::State& s, double y_t, double v_t, double t) {
    model::computeDynamics(model_, data_, s);
    ports::SensorReadings r;
    r.t_s = t;
    r.base_position_m = {s.p_WB.x(), s.p_WB.y()};
    r.base_angle_rad = 2 * std::atan2(s.q_WB.z(), s.q_WB.w());
    ccsim::test::readChaser(s, data_, r);
    r.target_position_m = {p_t_.x(), y_t};
    r.target_angle_rad = 0;
    r.target_velocity_mps = {0.0, v_t};
    const Eigen::VectorXd twist = data_.J_e * s.velocity(model_);
    const double depth = data_.p_WE.y() - (y_t + c_t_.y());
    double f = 0;
    if (present_ && depth > 0) f = std::max(0.0, k_e_ * depth + b_e_ * (twist(1) - v_t));
    r.contact_force_W_N = {0.0, f};
    r.contact_force_N = f;
    if (free_ && report_accel_) r.target_acceleration_mps2 = {0.0, f / m_t_};
    return r;
  }

  model::Model model_;
  model::Data data_;
  model::State state_;
  bool present_ = false, free_ = false, report_accel_ = false;
  double k_e_ = 1e6, b_e_ = 100, m_t_ = 0;
  Eigen::Vector2d p_t_ = Eigen::Vector2d::Zero(), c_t_ = Eigen::Vector2d::Zero();
  double v_t_ = 0;
  double force_N_ = 0, first_force_read_s_ = -1;
};

}  // namespace ccsim::modelplant
