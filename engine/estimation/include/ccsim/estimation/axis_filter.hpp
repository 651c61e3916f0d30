#pragma once
// A Kalman filter of one coordinate with a known acceleration input (docs/estimation.md):
//   state [p, v, d], p_{k+1} = p_k + v_k T + (a_k + d_k) T²/2, v_{k+1} = v_k + (a_k + d_k) T, d_{k+1} = d_k,
//   a_k from the model (the commanded torques through the controller's own dynamics), white acceleration noise of
//   density q (the model's error that changes fast) and d a random-walk acceleration of density q_d (the model's
//   error that persists: a mass or inertia wrong by 10 % under a steady push). Measurements of p and/or v with their
//   variances. Angles wrap their innovation to (−π, π]. With q_d = 0 and d = 0 it is the plain [p, v] filter.
// The bandwidth form: with position measurements of variance r every T seconds, q = ω⁴ r T gives the steady
// continuous-time [p, v] filter of natural frequency ω and damping ratio 1/√2 (the Kalman–Bucy double integrator);
// q_d = ω_d⁶ r T a triple integrator of bandwidth ω_d.
#include <Eigen/Core>
#include <algorithm>

namespace ccsim::estimation {

// Ideal sensors report exact values: the filters then get a variance this small instead of zero, so that every gain
// stays defined. The process noises scale with the same r (q = ω⁴ r T), so the filters keep their bandwidths: with
// ideal sensors the estimate is still a filter of the model's prediction errors, with no measurement noise.
inline constexpr double kExactVariance = 1e-18;
// A measurement's variance: σ² with noise, kExactVariance without.
inline double measurementVariance(bool noisy, double sigma) {
  return noisy ? std::max(sigma * sigma, kExactVariance) : kExactVariance;
}

class AxisFilter {
 public:
  // p, v: the initial state; var_p, var_v: their variances; q, q_d: the noise densities above.
  void init(double p, double v, double var_p, double var_v, double q, double q_d = 0, bool angle = false);
  void predict(double a, double T);
  void measurePosition(double z, double r);
  void measureVelocity(double z, double r);
  double p() const { return x_(0); }
  double v() const { return x_(1); }
  double bias() const { return x_(2); }
  double varP() const { return P_(0, 0); }
  double varV() const { return P_(1, 1); }

  // The noise density that gives a filter of bandwidth omega_radps on position measurements of variance r_p every
  // T seconds: ω⁴ r T for the white acceleration, ω⁶ r T for the random-walk bias.
  static double noiseForBandwidth(double omega_radps, double r_p, double T) {
    const double w2 = omega_radps * omega_radps;
    return w2 * w2 * r_p * T;
  }
  static double biasNoiseForBandwidth(double omega_radps, double r_p, double T) {
    const double w2 = omega_radps * omega_radps;
    return w2 * w2 * w2 * r_p * T;
  }

 private:
  void measure(int row, double innovation, double r);
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d P_ = Eigen::Matrix3d::Zero();
  double q_ = 0, q_d_ = 0;
  bool angle_ = false;
};

}  // namespace ccsim::estimation
