#include "ccsim/estimation/target_attitude_filter.hpp"

#include <cmath>

namespace ccsim::estimation {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

Eigen::Quaterniond expRotation(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  // sin(|θ|/2)/|θ| by its series below 1e-8 rad (1/2 to round-off there).
  const double s = angle > 1e-8 ? std::sin(0.5 * angle) / angle : 0.5;
  return Eigen::Quaterniond(std::cos(0.5 * angle), s * theta.x(), s * theta.y(), s * theta.z());
}

Eigen::Vector3d logRotation(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  if (n < 1e-12) return 2 * q.vec();  // 2 atan2(n, w) / n → 2 (w = 1 to round-off)
  return 2 * std::atan2(n, q.w()) / n * q.vec();
}

TargetAttitudeFilter::TargetAttitudeFilter(const Eigen::Matrix3d& I_T, double r_angle, double r_rate, double q_alpha)
    : I_(I_T), I_inv_(I_T.inverse()), r_angle_(r_angle), r_rate_(r_rate), q_alpha_(q_alpha) {}

void TargetAttitudeFilter::init(const Eigen::Quaterniond& q_WT, const Eigen::Vector3d& omega_W) {
  q_ = q_WT.normalized();
  omega_T_ = q_.conjugate() * omega_W;
  P_.setZero();
  P_.topLeftCorner<3, 3>().diagonal().setConstant(r_angle_);
  P_.bottomRightCorner<3, 3>().diagonal().setConstant(r_rate_);
}

TargetAttitudeFilter::Step TargetAttitudeFilter::step(const Eigen::Quaterniond& q, const Eigen::Vector3d& w0,
                                                       const Eigen::Vector3d& tau_W, double T, bool free) const {
  Step out;
  out.omega_T = w0;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();  // ∂ω̇/∂δω, ∂ω̇/∂δθ
  if (free) {
    const Eigen::Vector3d tau_T = q.conjugate() * tau_W;
    // The W moment in the true frame: Exp(−δθ) τ_T ≈ τ_T + τ_T × δθ, so ∂ω̇/∂δθ = I⁻¹ [τ_T]×.
    B = I_inv_ * cross(tau_T);
    auto wdot = [&](const Eigen::Vector3d& w) -> Eigen::Vector3d { return I_inv_ * (tau_T - w.cross(I_ * w)); };
    const Eigen::Vector3d w_half = w0 + 0.5 * T * wdot(w0);
    out.omega_T = w0 + T * wdot(w_half);
    A = I_inv_ * (cross(I_ * w_half) - cross(w_half) * I_);
  }
  const Eigen::Vector3d w_mean = 0.5 * (w0 + out.omega_T);
  out.q = (q * expRotation(w_mean * T)).normalized();
  Mat6 F = Mat6::Zero();
  F.topLeftCorner<3, 3>() = -cross(w_mean);
  F.topRightCorner<3, 3>().setIdentity();
  F.bottomLeftCorner<3, 3>() = B;
  F.bottomRightCorner<3, 3>() = A;
  out.Phi = Mat6::Identity() + F * T + 0.5 * (F * F) * (T * T);
  return out;
}

void TargetAttitudeFilter::predict(const Eigen::Vector3d& tau_W, double T, bool free) {
  const Step next = step(q_, omega_T_, tau_W, T, free);
  q_ = next.q;
  omega_T_ = next.omega_T;
  P_ = next.Phi * P_ * next.Phi.transpose();
  const double q = q_alpha_;
  P_.topLeftCorner<3, 3>().diagonal().array() += q * T * T * T / 3;
  P_.topRightCorner<3, 3>().diagonal().array() += q * T * T / 2;
  P_.bottomLeftCorner<3, 3>().diagonal().array() += q * T * T / 2;
  P_.bottomRightCorner<3, 3>().diagonal().array() += q * T;
}

void TargetAttitudeFilter::measure(const Eigen::Quaterniond& q_WT, const Eigen::Vector3d& omega_W) {
  Vec6 z;
  z.head<3>() = logRotation(q_.conjugate() * q_WT.normalized());
  z.tail<3>() = q_.conjugate() * omega_W - omega_T_;
  if (!z.allFinite()) return;  // a non-finite reading: the prediction stands (Eigen's LLT would not flag its NaN)
  // The rate seen in the estimated frame carries the attitude error too: R̂ᵀ R ω = ω + δθ × ω, so H = [I 0; −[ω]× I].
  Mat6 H = Mat6::Identity();
  H.bottomLeftCorner<3, 3>() = -cross(omega_T_);
  const Mat6 PHt = P_ * H.transpose();
  Mat6 S = H * PHt;
  S.diagonal().head<3>().array() += r_angle_;
  S.diagonal().tail<3>().array() += r_rate_;
  // K = P Hᵀ S⁻¹, by a Cholesky solve (S is symmetric positive definite): Kᵀ = S⁻¹ (P Hᵀ)ᵀ.
  const Eigen::LLT<Mat6> llt(S);
  if (llt.info() != Eigen::Success) return;  // S not positive definite: the prediction stands
  const Mat6 K = llt.solve(PHt.transpose()).transpose();
  const Vec6 dx = K * z;
  // Joseph form, (I − KH) P (I − KH)ᵀ + K R Kᵀ: positive semi-definite whatever the round-off.
  const Mat6 IK = Mat6::Identity() - K * H;
  Mat6 KR = K;
  KR.leftCols<3>() *= r_angle_;
  KR.rightCols<3>() *= r_rate_;
  P_ = IK * P_ * IK.transpose() + KR * K.transpose();
  P_ = (0.5 * (P_ + P_.transpose())).eval();
  q_ = (q_ * expRotation(dx.head<3>())).normalized();
  omega_T_ += dx.tail<3>();
}

}  // namespace ccsim::estimation
