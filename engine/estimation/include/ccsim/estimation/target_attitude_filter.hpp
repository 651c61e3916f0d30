#pragma once
// The target's attitude and angular velocity from the camera (docs/estimation.md, "Spatial estimator"): a
// multiplicative extended Kalman filter (MEKF) on the free rigid body. The state is the orientation q (W from the
// target's frame T) and the angular velocity ω in T; the filter's error state is [δθ, δω], δθ a small rotation in T
// (q_true = q ⊗ Exp(δθ)), with covariance P (6 × 6).
// - Predict over T: Euler's equations with the believed inertia I (target axes), ω̇ = I⁻¹ (τ − ω × I ω), τ the
//   measured push's moment about the CoM (from the wrist's six-axis F/T; 0 held), integrated by the midpoint rule,
//   q ← q ⊗ Exp(ω̄ T); the error dynamics δθ̇ = −[ω]× δθ + δω, δω̇ = I⁻¹ [τ]× δθ + I⁻¹ ([Iω]× − [ω]× I) δω,
//   discretised to second order, with white angular-acceleration noise of density q_α on each axis (the AxisFilter's [p, v] noise).
// - Measure: the camera's orientation, as the small body rotation Log(q⁻¹ ⊗ q_cam) (variance σ_θ² on each axis: the
//   camera's model, docs/sensors.md), and its angular velocity turned into T by the estimate (eq. 77's variance;
//   R̂ᵀ R ω = ω + δθ × ω, so its row is [−[ω]×, I]), in one update (Joseph form); then the reset q ← q ⊗ Exp(δθ),
//   ω ← ω + δω.
// Fixed-size matrices: no heap allocation per update.
#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace ccsim::estimation {

class TargetAttitudeFilter {
 public:
  // I_T: the believed inertia about the CoM, target axes; r_angle, r_rate: the measurements' variances (rad², (rad/s)²);
  // q_alpha: the angular-acceleration noise density ((rad/s²)² s).
  TargetAttitudeFilter(const Eigen::Matrix3d& I_T, double r_angle, double r_rate, double q_alpha);
  // The first readings: q (W from T) and ω (W), with the measurements' variances.
  void init(const Eigen::Quaterniond& q_WT, const Eigen::Vector3d& omega_W);
  // Over T seconds under the moment tau_W (W) about the CoM; `free`: false (held) predicts a constant rate.
  void predict(const Eigen::Vector3d& tau_W, double T, bool free);
  // The camera's orientation (W from T) and angular velocity (W).
  void measure(const Eigen::Quaterniond& q_WT, const Eigen::Vector3d& omega_W);

  // The filter's one-step model, what predict() applies: the state after T under tau_W (W) from (q, ω_T), and the
  // error-state transition Φ (second order in T). Public for its test against the step's own finite differences.
  struct Step {
    Eigen::Quaterniond q;
    Eigen::Vector3d omega_T;
    Eigen::Matrix<double, 6, 6> Phi;
  };
  Step step(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_T, const Eigen::Vector3d& tau_W, double T,
            bool free) const;

  const Eigen::Quaterniond& orientation() const { return q_; }               // W from T
  Eigen::Vector3d angularVelocityW() const { return q_ * omega_T_; }
  const Eigen::Vector3d& angularVelocityT() const { return omega_T_; }
  const Eigen::Matrix<double, 6, 6>& covariance() const { return P_; }

 private:
  Eigen::Matrix3d I_, I_inv_;
  double r_angle_, r_rate_, q_alpha_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_T_ = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
};

// Exp of a rotation vector as a unit quaternion, and Log of a unit quaternion (the short way: w ≥ 0).
Eigen::Quaterniond expRotation(const Eigen::Vector3d& theta);
Eigen::Vector3d logRotation(const Eigen::Quaterniond& q);

}  // namespace ccsim::estimation
