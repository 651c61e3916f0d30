#pragma once
// The state estimator between the sensors and the law (docs/estimation.md). It sees only SensorReadings and the
// commands the controller sent, never the plant, and writes its estimate in the same shape, so a law reads it
// exactly as it would read the sensors (controller.estimator.type: none passes the readings through unchanged).
//
// kalman: one Kalman filter per measured pose coordinate (base x, y and attitude; EE x, y and angle; target x, y
// and angle), each driven by the acceleration the controller's own model predicts from the commanded torques and
// the measured contact force (M_q v̇_q = Q − c_q + J_eᵀ F_on_EE), with the cameras, the attitude and the gyro as
// measurements; a wheel-rate filter driven the same way; the joint rates from the filtered EE and base velocities
// through the arm's Jacobian; the target's acceleration from the measured force and the believed target mass.
// Everything is sized in the constructor: no heap allocation per update.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "ccsim/estimation/axis_filter.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::estimation {

class Estimator {
 public:
  explicit Estimator(const scenario::Scenario& s);
  // One manipulator tick: `in` sampled now, `applied` the command held since the previous tick (zero before the
  // first), `spacecraft_tick` whether the attitude and gyro readings are fresh. Writes the estimate into `out`.
  void update(const ports::SensorReadings& in, const ports::ActuatorCommand& applied, bool spacecraft_tick,
              ports::SensorReadings& out);

 private:
  void start(const ports::SensorReadings& in);
  void predictAccelerations(const ports::SensorReadings& prev, const ports::ActuatorCommand& applied);
  // update's stages, in order.
  void holdTarget();
  void predict(const ports::ActuatorCommand& applied);
  void measure(const ports::SensorReadings& in, bool spacecraft_tick);
  void writeEstimate(const ports::SensorReadings& in, ports::SensorReadings& out) const;
  void writeJointRates(const ports::SensorReadings& in, ports::SensorReadings& out);

  model::Model model_;
  model::Data data_;
  model::State state_;
  double dt_s_;
  double target_mass_kg_, target_inertia_kgm2_;
  Eigen::Vector2d contact_point_T_;
  // Measurement variances.
  double r_pos_, r_ee_angle_, r_target_angle_, r_attitude_, r_gyro_, r_wheel_;
  double q_base_, q_attitude_, q_ee_, q_ee_angle_, q_target_, q_target_angle_, q_wheel_, qd_ee_, qd_ee_angle_;
  bool started_ = false, holding_ = false;
  AxisFilter base_x_, base_y_, base_theta_, ee_x_, ee_y_, ee_theta_, target_x_, target_y_, target_theta_;
  std::vector<AxisFilter> wheels_;
  // The previous tick's estimate (the state the model's accelerations are evaluated at) and scratch.
  ports::SensorReadings prev_;
  Eigen::VectorXd v_q_, rhs_, a_q_, a_e_, v_arm_rhs_, q_dot_;
  Eigen::Vector3d f_on_ee_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> arm_lu_;
  Eigen::MatrixXd J_arm_;
};

// nullptr for controller.estimator.type: none.
std::unique_ptr<Estimator> makeEstimator(const scenario::Scenario& s);

}  // namespace ccsim::estimation
