#pragma once
// The model's private parts, shared by its files (model.cpp: the model and its checks; state.cpp; data.cpp: the
// workspace; kinematics.cpp; dynamics.cpp; reduced.cpp: the reduced Euler-angle form; momentum.cpp).
//
// Everything is computed once, spatially, in the spatial velocity coordinates
// v_s = [v_b (3), ω_b (3), q̇_rw, q̇]; a planar model is the restriction of the same Lagrangian to the planar
// submanifold, v_s = S v_q with S the constant selection of (v_x, v_y, ω_z, q̇_rw, q̇), so
// M_q = Sᵀ M_s S, c_q = Sᵀ c_s, J_e = rows (v_x, v_y, ω_z) of J_e,s S (S constant: no Ṡ term).
//
// Joint space (eq. 3) by body Jacobians (Jourdain's principle, valid for the quasi-velocities v_b, ω_b):
//   M = Σ_i J_iᵀ diag(m_i I, I_i,W) J_i,   c = Σ_i J_iᵀ [m_i a_i⁰; I_i,W α_i⁰ + ω_i × I_i,W ω_i],
// with J_i the CoM linear / angular Jacobian of body i and (a_i⁰, α_i⁰) = J̇_i v its velocity-product
// accelerations (the accelerations at v̇ = 0), computed by a forward recursion.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/model/model.hpp"

namespace ccsim::model {
namespace detail {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kUnitTol = 1e-9;    // unit axes, orthonormal rotations
constexpr double kPlaneTol = 1e-12;  // "in the plane" for planar descriptions

inline Matrix3d skew(const Vector3d& v) {
  Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("model description: " + what);
}

inline bool finite(const Eigen::Ref<const MatrixXd>& a) { return a.allFinite(); }

inline void checkRotation(const Matrix3d& R, const std::string& what) {
  require(finite(R), what + " is not finite");
  require((R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff() < kUnitTol && R.determinant() > 0,
          what + " is not a rotation matrix");
}

inline void checkInertia(const BodyInertia& b, const std::string& what, bool needs_mass) {
  require(std::isfinite(b.mass_kg) && finite(b.com_m) && finite(b.inertia_kgm2), what + ": non-finite inertia data");
  require(needs_mass ? b.mass_kg > 0 : b.mass_kg >= 0, what + (needs_mass ? ": mass must be > 0" : ": mass must be >= 0"));
  const Matrix3d& I = b.inertia_kgm2;
  require((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * (1 + I.cwiseAbs().maxCoeff()),
          what + ": inertia tensor is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(I, Eigen::EigenvaluesOnly);
  require(es.eigenvalues().minCoeff() >= -1e-12 * (1 + I.cwiseAbs().maxCoeff()),
          what + ": inertia tensor is not positive semi-definite");
}

inline bool alongZ(const Vector3d& a) { return std::fabs(a.x()) <= kPlaneTol && std::fabs(a.y()) <= kPlaneTol; }
inline bool inPlane(const Vector3d& p) { return std::fabs(p.z()) <= kPlaneTol; }
inline bool aboutZ(const Matrix3d& R) {
  return std::fabs(R(0, 2)) <= kPlaneTol && std::fabs(R(1, 2)) <= kPlaneTol && std::fabs(R(2, 0)) <= kPlaneTol &&
         std::fabs(R(2, 1)) <= kPlaneTol && std::fabs(R(2, 2) - 1) <= kPlaneTol;
}

// ZYX Euler angles θ = [φ, θ, ψ] with R = Rz(ψ) Ry(θ) Rx(φ).
inline Vector3d eulerZyx(const Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0))),
          std::atan2(R(1, 0), R(0, 0))};
}

// E(θ): ω_W = E θ̇ = ψ̇ e_z + θ̇ Rz e_y + φ̇ Rz Ry e_x (columns for φ̇, θ̇, ψ̇).
inline Matrix3d eulerRateMatrix(const Vector3d& e) {
  const double ct = std::cos(e.y()), st = std::sin(e.y()), cp = std::cos(e.z()), sp = std::sin(e.z());
  Matrix3d E;
  E << cp * ct, -sp, 0, sp * ct, cp, 0, -st, 0, 1;
  return E;
}

// Ė(θ, θ̇), differentiated analytically.
inline Matrix3d eulerRateMatrixDot(const Vector3d& e, const Vector3d& ed) {
  const double ct = std::cos(e.y()), st = std::sin(e.y()), cp = std::cos(e.z()), sp = std::sin(e.z());
  const double td = ed.y(), pd = ed.z();
  Matrix3d Ed;
  Ed << -sp * pd * ct - cp * st * td, -cp * pd, 0, cp * pd * ct - sp * st * td, -sp * pd, 0, -ct * td, 0, 0;
  return Ed;
}

// Geometric Jacobian column block for a point p attached to the chain, base columns (v_b, ω_b).
template <typename Block>
void baseColumns(Block&& J, const Vector3d& p, const Vector3d& p_B) {
  J.template topLeftCorner<3, 3>().setIdentity();
  J.template topRightCorner<3, 3>() = -skew(p - p_B);  // v = v_b + ω_b × (p − p_B)
  J.template bottomLeftCorner<3, 3>().setZero();
  J.template bottomRightCorner<3, 3>().setIdentity();
}

// kinematics.cpp: the state's sizes against the model; the poses of every body (CoMs, world-frame inertias); their
// velocities and velocity-product accelerations.
void checkState(const Model& m, const State& s);
void poses(const Model& m, Data& d, const State& s);
void velocities(const Model& m, Data& d, const State& s);

}  // namespace detail

using namespace detail;

// The workspace behind Data (data.cpp sizes it).
struct Data::Work {
  int nvs = 0;                         // spatial velocity size 6 + N_rw + N_m
  int nb = 0;                          // bodies: base, wheels, links
  std::vector<int> idx;                // model coordinate k is spatial coordinate idx[k] (the selection S)
  // Per body (0: base, 1..N_rw: wheels, then links).
  std::vector<double> mass;
  std::vector<Matrix3d> I_W;           // about the CoM, W axes
  std::vector<Vector3d> p_com, v_com, omega, a0, alpha0;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> J;  // [CoM linear; angular] Jacobian, active columns
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> DJ; // diag(m I, I_W) J
  std::vector<std::vector<int>> cols;  // active spatial columns of J
  // Links: joint origins, axes, origin velocities and velocity-product accelerations, in W.
  std::vector<Vector3d> o, z, v_o, a_o;
  std::vector<Vector3d> wheel_axis_W;
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  // Spatial joint-space quantities.
  VectorXd v_s, c_s;
  MatrixXd M_s, Je_s;
  Eigen::Matrix<double, 6, 1> Jdv_s;
  VectorXd v_q, v_task;
  // Reduced form (docs/model.md). x' = [v_b, q̇_rw | ω_b, v_e, ω_e] = [u | c]: eq. (12) reordered.
  MatrixXd Jx, G, MG, Mx, Minv_JxT, Lambda, Jcx_T, Jex_T, K_T, Jbar_c, Jbar_e, Estar, Edstar, EtM;
  VectorXd Jdx, cx, cbar, vbar, tmp_c;
  MatrixXd Jc, A, Lambda_c;            // direct route: controlled rows of J_x, M⁻¹ J_cᵀ, J_c M⁻¹ J_cᵀ
  VectorXd y;
  Eigen::LLT<MatrixXd> llt_Lambda_c;
  Eigen::LDLT<MatrixXd> ldlt_M;
  Eigen::LLT<MatrixXd> llt_M, llt_Lambda, llt_Muu;
  Eigen::PartialPivLU<MatrixXd> lu_Jx;
};

}  // namespace ccsim::model
