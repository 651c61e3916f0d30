#pragma once
// The spatial estimator (docs/estimation.md, "Spatial estimator"; controller.estimator.type: kalman on a spatial
// system): between the spatial sensors and the spatial law, it sees only ports::SpatialSensorReadings and the commands
// the law sent, never the plant, and writes its estimate in the same shape. One Kalman filter (AxisFilter) per
// coordinate, each driven by the acceleration the controller's own model predicts from the commanded torques and the
// measured contact force (M_q v̇_q = Q − c_q + J_eᵀ F_on_EE):
// - the base's CoM position on each world axis, on the camera;
// - each joint on its encoder (quantised: variance q²/12), with the bias state of the EE filters (the model's
//   persistent error), so the joint rates come from the encoders' angles and the model instead of eq. 77's first
//   differences (the planar estimator takes them from the EE's filtered velocity through J_arm⁻¹, which a redundant
//   arm does not have);
// - each wheel's rate on its encoder's rate;
// - the target's CoM on each world axis, on the camera, driven by the measured push F / m_t;
// - the target's attitude and angular velocity (TargetAttitudeFilter, a multiplicative EKF on Euler's equations with
//   the believed inertia, the push's moment from the wrist's six-axis F/T), on the camera's orientation and rate.
// The attitude (the gyro integrated), the gyro's rate and the EE's orientation pass through. Everything is sized in
// the constructor: no heap allocation per update (but the one rebuild of the model at a grasp).
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <vector>

#include "ccsim/estimation/axis_filter.hpp"
#include "ccsim/estimation/target_attitude_filter.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/ports/spatial_ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::estimation {

class SpatialEstimator {
 public:
  explicit SpatialEstimator(const scenario::Scenario& s);
  // One manipulator tick: `in` sampled now, `applied` the command held since the previous tick (empty before the
  // first). Writes the estimate into `out`.
  void update(const ports::SpatialSensorReadings& in, const ports::ActuatorCommand& applied,
              ports::SpatialSensorReadings& out);

 private:
  void start(const ports::SpatialSensorReadings& in);
  void predictAccelerations(const ports::SpatialSensorReadings& r, const ports::ActuatorCommand& applied);
  void holdTarget();

  model::Model model_;
  model::Data data_;
  model::State state_;
  double dt_s_, target_mass_kg_;
  Eigen::Matrix3d target_inertia_T_ = Eigen::Matrix3d::Zero();  // believed, about its CoM, target axes
  bool holding_ = false;  // the target is a payload of the model (holdTarget)
  double r_pos_, r_encoder_, r_wheel_, q_base_, q_joint_, qd_joint_, q_target_, q_wheel_;
  bool started_ = false;
  AxisFilter base_[3], target_[3];
  std::optional<TargetAttitudeFilter> target_attitude_;  // with a target
  std::vector<AxisFilter> joints_, wheels_;
  ports::SpatialSensorReadings prev_;
  Eigen::VectorXd rhs_, a_q_, f_on_ee_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

// nullptr for controller.estimator.type: none.
std::unique_ptr<SpatialEstimator> makeSpatialEstimator(const scenario::Scenario& s);

}  // namespace ccsim::estimation
