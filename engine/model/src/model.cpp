// Floating-base rigid-body model (paper Sec. II), docs/model.md.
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
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ccsim/model/model.hpp"

namespace ccsim::model {

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kUnitTol = 1e-9;    // unit axes, orthonormal rotations
constexpr double kPlaneTol = 1e-12;  // "in the plane" for planar descriptions

Matrix3d skew(const Vector3d& v) {
  Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("model description: " + what);
}

bool finite(const Eigen::Ref<const MatrixXd>& a) { return a.allFinite(); }

void checkRotation(const Matrix3d& R, const std::string& what) {
  require(finite(R), what + " is not finite");
  require((R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff() < kUnitTol && R.determinant() > 0,
          what + " is not a rotation matrix");
}

void checkInertia(const BodyInertia& b, const std::string& what, bool needs_mass) {
  require(std::isfinite(b.mass_kg) && finite(b.com_m) && finite(b.inertia_kgm2), what + ": non-finite inertia data");
  require(needs_mass ? b.mass_kg > 0 : b.mass_kg >= 0, what + (needs_mass ? ": mass must be > 0" : ": mass must be >= 0"));
  const Matrix3d& I = b.inertia_kgm2;
  require((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * (1 + I.cwiseAbs().maxCoeff()),
          what + ": inertia tensor is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(I, Eigen::EigenvaluesOnly);
  require(es.eigenvalues().minCoeff() >= -1e-12 * (1 + I.cwiseAbs().maxCoeff()),
          what + ": inertia tensor is not positive semi-definite");
}

bool alongZ(const Vector3d& a) { return std::fabs(a.x()) <= kPlaneTol && std::fabs(a.y()) <= kPlaneTol; }
bool inPlane(const Vector3d& p) { return std::fabs(p.z()) <= kPlaneTol; }
bool aboutZ(const Matrix3d& R) {
  return std::fabs(R(0, 2)) <= kPlaneTol && std::fabs(R(1, 2)) <= kPlaneTol && std::fabs(R(2, 0)) <= kPlaneTol &&
         std::fabs(R(2, 1)) <= kPlaneTol && std::fabs(R(2, 2) - 1) <= kPlaneTol;
}

// ZYX Euler angles θ = [φ, θ, ψ] with R = Rz(ψ) Ry(θ) Rx(φ).
Vector3d eulerZyx(const Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0))),
          std::atan2(R(1, 0), R(0, 0))};
}

// E(θ): ω_W = E θ̇ = ψ̇ e_z + θ̇ Rz e_y + φ̇ Rz Ry e_x (columns for φ̇, θ̇, ψ̇).
Matrix3d eulerRateMatrix(const Vector3d& e) {
  const double ct = std::cos(e.y()), st = std::sin(e.y()), cp = std::cos(e.z()), sp = std::sin(e.z());
  Matrix3d E;
  E << cp * ct, -sp, 0, sp * ct, cp, 0, -st, 0, 1;
  return E;
}

// Ė(θ, θ̇), differentiated analytically.
Matrix3d eulerRateMatrixDot(const Vector3d& e, const Vector3d& ed) {
  const double ct = std::cos(e.y()), st = std::sin(e.y()), cp = std::cos(e.z()), sp = std::sin(e.z());
  const double td = ed.y(), pd = ed.z();
  Matrix3d Ed;
  Ed << -sp * pd * ct - cp * st * td, -cp * pd, 0, cp * pd * ct - sp * st * td, -sp * pd, 0, -ct * td, 0, 0;
  return Ed;
}

}  // namespace

// ----------------------------------------------------------------------------------------------------------
// Workspace.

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

// ----------------------------------------------------------------------------------------------------------
// Model.

Model Model::build(const Description& d) {
  const bool planar = d.dimension == Dimension::Planar;
  require(!d.links.empty(), "the arm needs at least one link (the EE is on the last link)");
  checkInertia(d.base, "base", true);
  require(d.base.com_m.cwiseAbs().maxCoeff() == 0, "base.com_m must be zero (the base frame is at the base CoM)");
  if (!planar) {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> es(d.base.inertia_kgm2, Eigen::EigenvaluesOnly);
    require(es.eigenvalues().minCoeff() > 0, "base inertia must be positive definite in a spatial model");
  } else {
    require(d.base.inertia_kgm2(2, 2) > 0, "base inertia about z must be > 0");
  }
  for (std::size_t k = 0; k < d.wheels.size(); ++k) {
    const auto& w = d.wheels[k];
    const std::string name = "wheel " + std::to_string(k + 1);
    require(finite(w.axis_B) && finite(w.position_B) && std::isfinite(w.mass_kg) && std::isfinite(w.spin_inertia_kgm2) &&
                std::isfinite(w.transverse_inertia_kgm2),
            name + ": non-finite data");
    require(std::fabs(w.axis_B.norm() - 1) < kUnitTol, name + ": axis_B must be a unit vector");
    require(w.mass_kg >= 0, name + ": mass must be >= 0");
    require(w.spin_inertia_kgm2 > 0, name + ": spin inertia must be > 0");
    require(w.transverse_inertia_kgm2 >= 0, name + ": transverse inertia must be >= 0");
    if (planar) {
      require(alongZ(w.axis_B), name + ": a planar model needs the spin axis along ±z");
      require(inPlane(w.position_B), name + ": a planar model needs position_B.z = 0");
    }
  }
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const auto& l = d.links[i];
    const std::string name = "link " + std::to_string(i + 1);
    require(finite(l.joint_position_parent_m) && finite(l.axis), name + ": non-finite joint data");
    checkRotation(l.joint_rotation_parent, name + ": joint_rotation_parent");
    require(std::fabs(l.axis.norm() - 1) < kUnitTol, name + ": axis must be a unit vector");
    checkInertia(l.inertia, name, true);
    if (planar) {
      require(alongZ(l.axis), name + ": a planar model needs the joint axis along ±z");
      require(inPlane(l.joint_position_parent_m), name + ": a planar model needs joint_position_parent_m.z = 0");
      require(aboutZ(l.joint_rotation_parent), name + ": a planar model needs joint_rotation_parent about z");
      require(inPlane(l.inertia.com_m), name + ": a planar model needs com_m.z = 0");
    }
  }
  require(finite(d.ee_position_last_m), "ee_position_last_m is not finite");
  checkRotation(d.ee_rotation_last, "ee_rotation_last");
  if (planar) {
    require(inPlane(d.ee_position_last_m), "a planar model needs ee_position_last_m.z = 0");
    require(aboutZ(d.ee_rotation_last), "a planar model needs ee_rotation_last about z");
  }

  Model m;
  m.d_ = d;
  m.n_lin_ = planar ? 2 : 3;
  m.n_ang_ = planar ? 1 : 3;
  m.n_base_ = m.n_lin_ + m.n_ang_;
  m.nv_ = m.n_base_ + m.nWheels() + m.nJoints();
  m.total_mass_ = d.base.mass_kg;
  for (const auto& w : d.wheels) m.total_mass_ += w.mass_kg;
  for (const auto& l : d.links) m.total_mass_ += l.inertia.mass_kg;
  return m;
}

// ----------------------------------------------------------------------------------------------------------
// State.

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

void State::setPlanar(double x, double y, double theta, double vx, double vy, double omega,
                      const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
                      const std::vector<double>& joint_rates) {
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    q[j] = joint_angles[static_cast<std::size_t>(j)];
    qd[j] = joint_rates[static_cast<std::size_t>(j)];
  }
  for (Eigen::Index w = 0; w < qd_rw.size(); ++w) qd_rw[w] = wheel_rates[static_cast<std::size_t>(w)];
  p_WB = Vector3d(x, y, 0);
  q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vector3d::UnitZ()));
  v_WB = Vector3d(vx, vy, 0);
  omega_W = Vector3d(0, 0, omega);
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

// ----------------------------------------------------------------------------------------------------------
// Data.

Data::Data(const Model& m) : work(std::make_shared<Work>()) {
  const int nr = m.nWheels(), nm = m.nJoints(), nv = m.nv(), nt = m.nTask();
  T_WL.assign(static_cast<std::size_t>(nm), Eigen::Isometry3d::Identity());
  p_W_com.assign(static_cast<std::size_t>(nm), Vector3d::Zero());
  T_WW.assign(static_cast<std::size_t>(nr), Eigen::Isometry3d::Identity());
  T_WE.setIdentity();
  p_WE.setZero();
  M_q.setZero(nv, nv);
  c_q.setZero(nv);
  J_e.setZero(nt, nv);
  Jdot_e_v.setZero(nt);
  const int nc = m.nControlled(), na = m.nAngular();
  M_bar_star.setZero(nc, nc);
  c_bar_star.setZero(nc);
  Jc_bar_star_T.setZero(nc, m.nActuators());
  Je_bar_star_T.setZero(nc, nt);
  theta_b.setZero(na);
  theta_e.setZero(na);
  theta_b_dot.setZero(na);
  theta_e_dot.setZero(na);

  Work& w = *work;
  w.nvs = 6 + nr + nm;
  w.nb = 1 + nr + nm;
  if (m.dimension() == Dimension::Planar) {
    w.idx = {0, 1, 5};
    for (int k = 0; k < nr + nm; ++k) w.idx.push_back(6 + k);
  } else {
    for (int k = 0; k < w.nvs; ++k) w.idx.push_back(k);
  }
  const auto nb = static_cast<std::size_t>(w.nb);
  w.mass.assign(nb, 0);
  w.I_W.assign(nb, Matrix3d::Zero());
  for (auto* v : {&w.p_com, &w.v_com, &w.omega, &w.a0, &w.alpha0}) v->assign(nb, Vector3d::Zero());
  w.J.resize(nb);
  w.DJ.resize(nb);
  w.cols.resize(nb);
  for (int b = 0; b < w.nb; ++b) {
    auto& c = w.cols[static_cast<std::size_t>(b)];
    for (int k = 0; k < 6; ++k) c.push_back(k);
    if (b >= 1 && b <= nr) c.push_back(6 + (b - 1));                       // the wheel's own rate
    if (b > nr)
      for (int j = 0; j <= b - 1 - nr; ++j) c.push_back(6 + nr + j);      // joints up to this link
    w.J[static_cast<std::size_t>(b)].setZero(6, static_cast<int>(c.size()));
    w.DJ[static_cast<std::size_t>(b)].setZero(6, static_cast<int>(c.size()));
  }
  for (auto* v : {&w.o, &w.z, &w.v_o, &w.a_o}) v->assign(static_cast<std::size_t>(nm), Vector3d::Zero());
  w.wheel_axis_W.assign(static_cast<std::size_t>(nr), Vector3d::Zero());
  w.v_s.setZero(w.nvs);
  w.c_s.setZero(w.nvs);
  w.M_s.setZero(w.nvs, w.nvs);
  w.Je_s.setZero(6, w.nvs);
  w.Jdv_s.setZero();
  w.v_q.setZero(nv);
  w.v_task.setZero(nt);

  // Reduced form: x' = [v_b (nl), q̇_rw (nr) | ω_b (na), v_e, ω_e (nt)], x' = J_x' v_q (eq. 13–14 reordered).
  const int nl = m.nLinear(), nx = m.nBase() + nr + nt;
  w.Jx.setZero(nx, nv);
  w.Jx.topLeftCorner(nl, nl).setIdentity();                              // v_b rows
  w.Jx.block(nl, m.nBase(), nr, nr).setIdentity();                       // q̇_rw rows
  w.Jx.block(nl + nr, nl, na, na).setIdentity();                         // ω_b rows
  w.Jdx.setZero(nx);
  w.Jc.setZero(nc, nv);
  w.Jc.block(0, nl, na, na).setIdentity();                               // ω_b rows
  w.A.setZero(nv, nc);
  w.Lambda_c.setZero(nc, nc);
  w.y.setZero(nv);
  w.llt_Lambda_c = Eigen::LLT<MatrixXd>(nc);
  w.G.setZero(nv, nx);
  w.MG.setZero(nv, nx);
  w.Mx.setZero(nx, nx);
  w.Minv_JxT.setZero(nv, nx);
  w.Lambda.setZero(nx, nx);
  w.Jcx_T.setZero(nx, m.nActuators());
  w.Jex_T.setZero(nx, nt);
  w.cx.setZero(nx);
  const int nu = nl + nr;
  w.K_T.setZero(nu, nc);
  w.Jbar_c.setZero(nc, m.nActuators());
  w.Jbar_e.setZero(nc, nt);
  w.cbar.setZero(nc);
  w.vbar.setZero(nc);
  w.tmp_c.setZero(nc);
  w.Estar.setIdentity(nc, nc);
  w.Edstar.setZero(nc, nc);
  w.EtM.setZero(nc, nc);
  w.ldlt_M = Eigen::LDLT<MatrixXd>(nv);
  w.llt_M = Eigen::LLT<MatrixXd>(nv);
  w.llt_Lambda = Eigen::LLT<MatrixXd>(nx);
  w.llt_Muu = Eigen::LLT<MatrixXd>(nu);
  w.lu_Jx = Eigen::PartialPivLU<MatrixXd>(nx);
}

// ----------------------------------------------------------------------------------------------------------
// Kinematics.

namespace {

void checkState(const Model& m, const State& s) {
  if (s.q.size() != m.nJoints() || s.qd.size() != m.nJoints() || s.q_rw.size() != m.nWheels() ||
      s.qd_rw.size() != m.nWheels())
    throw std::invalid_argument("model: state sizes do not match the model (q, qd: N_m; q_rw, qd_rw: N_rw)");
}

// Poses of every body, CoMs and world-frame inertias.
void poses(const Model& m, Data& d, const State& s) {
  checkState(m, s);
  Data::Work& w = *d.work;
  const Description& D = m.description();
  const int nr = m.nWheels(), nm = m.nJoints();
  const Matrix3d R_WB = s.q_WB.normalized().toRotationMatrix();
  w.T_WB.linear() = R_WB;
  w.T_WB.translation() = s.p_WB;
  w.mass[0] = D.base.mass_kg;
  w.p_com[0] = s.p_WB;
  w.I_W[0].noalias() = R_WB * D.base.inertia_kgm2 * R_WB.transpose();
  for (int k = 0; k < nr; ++k) {
    const auto& wd = D.wheels[static_cast<std::size_t>(k)];
    const auto b = static_cast<std::size_t>(1 + k);
    const Vector3d a_W = R_WB * wd.axis_B;
    w.wheel_axis_W[static_cast<std::size_t>(k)] = a_W;
    w.mass[b] = wd.mass_kg;
    w.p_com[b] = s.p_WB + R_WB * wd.position_B;
    // Axisymmetric: I_t (1 − a aᵀ) + I_s a aᵀ, independent of the wheel angle.
    w.I_W[b] = wd.transverse_inertia_kgm2 * Matrix3d::Identity() +
               (wd.spin_inertia_kgm2 - wd.transverse_inertia_kgm2) * a_W * a_W.transpose();
    auto& T = d.T_WW[static_cast<std::size_t>(k)];
    T.linear() = R_WB * Eigen::AngleAxisd(s.q_rw(k), wd.axis_B).toRotationMatrix();
    T.translation() = w.p_com[b];
  }
  Matrix3d R_parent = R_WB;
  Vector3d o_parent = s.p_WB;
  for (int i = 0; i < nm; ++i) {
    const auto& l = D.links[static_cast<std::size_t>(i)];
    const auto iu = static_cast<std::size_t>(i);
    const auto b = static_cast<std::size_t>(1 + nr + i);
    const Matrix3d R_pre = R_parent * l.joint_rotation_parent;
    const Matrix3d R_i = R_pre * Eigen::AngleAxisd(s.q(i), l.axis).toRotationMatrix();
    w.o[iu] = o_parent + R_parent * l.joint_position_parent_m;
    w.z[iu] = R_pre * l.axis;
    d.T_WL[iu].linear() = R_i;
    d.T_WL[iu].translation() = w.o[iu];
    w.p_com[b] = w.o[iu] + R_i * l.inertia.com_m;
    d.p_W_com[iu] = w.p_com[b];
    w.mass[b] = l.inertia.mass_kg;
    w.I_W[b].noalias() = R_i * l.inertia.inertia_kgm2 * R_i.transpose();
    R_parent = R_i;
    o_parent = w.o[iu];
  }
  d.p_WE = o_parent + R_parent * D.ee_position_last_m;
  d.T_WE.linear() = R_parent * D.ee_rotation_last;
  d.T_WE.translation() = d.p_WE;
  d.ee_angle_rad = std::atan2(d.T_WE.linear()(1, 0), d.T_WE.linear()(0, 0));
}

// Body velocities (CoM linear, angular) and velocity-product accelerations a⁰ = J̇ v, α⁰ (v̇ = 0), in W.
void velocities(const Model& m, Data& d, const State& s) {
  Data::Work& w = *d.work;
  const int nr = m.nWheels(), nm = m.nJoints();
  const Vector3d& v_b = s.v_WB;
  const Vector3d& w_b = s.omega_W;
  w.v_com[0] = v_b;
  w.omega[0] = w_b;
  w.a0[0].setZero();
  w.alpha0[0].setZero();
  for (int k = 0; k < nr; ++k) {
    const auto b = static_cast<std::size_t>(1 + k);
    const Vector3d rho = w.p_com[b] - s.p_WB;
    const Vector3d spin = w.wheel_axis_W[static_cast<std::size_t>(k)] * s.qd_rw(k);
    w.v_com[b] = v_b + w_b.cross(rho);
    w.omega[b] = w_b + spin;
    w.a0[b] = w_b.cross(w_b.cross(rho));
    w.alpha0[b] = w_b.cross(spin);  // the axis turns with the base
  }
  Vector3d w_p = w_b, v_p = v_b, a_p = Vector3d::Zero(), al_p = Vector3d::Zero(), o_p = s.p_WB;
  for (int i = 0; i < nm; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const auto b = static_cast<std::size_t>(1 + nr + i);
    const Vector3d r = w.o[iu] - o_p;           // fixed in the parent frame
    const Vector3d spin = w.z[iu] * s.qd(i);
    w.v_o[iu] = v_p + w_p.cross(r);
    w.a_o[iu] = a_p + al_p.cross(r) + w_p.cross(w_p.cross(r));
    const Vector3d w_i = w_p + spin;
    const Vector3d al_i = al_p + w_p.cross(spin);  // ż_i = ω_parent × z_i
    const Vector3d rc = w.p_com[b] - w.o[iu];
    w.omega[b] = w_i;
    w.alpha0[b] = al_i;
    w.v_com[b] = w.v_o[iu] + w_i.cross(rc);
    w.a0[b] = w.a_o[iu] + al_i.cross(rc) + w_i.cross(w_i.cross(rc));
    w_p = w_i;
    v_p = w.v_o[iu];
    a_p = w.a_o[iu];
    al_p = al_i;
    o_p = w.o[iu];
  }
}

// Geometric Jacobian column block for a point p attached to the chain, base columns (v_b, ω_b).
template <typename Block>
void baseColumns(Block&& J, const Vector3d& p, const Vector3d& p_B) {
  J.template topLeftCorner<3, 3>().setIdentity();
  J.template topRightCorner<3, 3>() = -skew(p - p_B);  // v = v_b + ω_b × (p − p_B)
  J.template bottomLeftCorner<3, 3>().setZero();
  J.template bottomRightCorner<3, 3>().setIdentity();
}

}  // namespace

void forwardKinematics(const Model& m, Data& d, const State& s) { poses(m, d, s); }

void computeDynamics(const Model& m, Data& d, const State& s) {
  poses(m, d, s);
  velocities(m, d, s);
  Data::Work& w = *d.work;
  const int nr = m.nWheels(), nm = m.nJoints();
  w.M_s.setZero();
  w.c_s.setZero();
  for (int b = 0; b < w.nb; ++b) {
    const auto bu = static_cast<std::size_t>(b);
    auto& J = w.J[bu];
    auto& DJ = w.DJ[bu];
    const auto& cols = w.cols[bu];
    const int k = static_cast<int>(cols.size());
    baseColumns(J.leftCols<6>(), w.p_com[bu], s.p_WB);
    if (b >= 1 && b <= nr) {
      J.col(6).head<3>().setZero();
      J.col(6).tail<3>() = w.wheel_axis_W[static_cast<std::size_t>(b - 1)];
    } else if (b > nr) {
      for (int j = 0; j < k - 6; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        J.col(6 + j).head<3>() = w.z[ju].cross(w.p_com[bu] - w.o[ju]);
        J.col(6 + j).tail<3>() = w.z[ju];
      }
    }
    DJ.topRows<3>() = w.mass[bu] * J.topRows<3>();
    DJ.bottomRows<3>().noalias() = w.I_W[bu] * J.bottomRows<3>();
    // M += Jᵀ diag(m, I_W) J, upper triangle (symmetrised below).
    for (int a = 0; a < k; ++a)
      for (int c = a; c < k; ++c) w.M_s(cols[static_cast<std::size_t>(a)], cols[static_cast<std::size_t>(c)]) +=
          J.col(a).dot(DJ.col(c));
    // c += Jᵀ [m a⁰; I α⁰ + ω × I ω] (Newton–Euler at v̇ = 0, gyroscopic terms included).
    Eigen::Matrix<double, 6, 1> f;
    f.head<3>() = w.mass[bu] * w.a0[bu];
    f.tail<3>() = w.I_W[bu] * w.alpha0[bu] + w.omega[bu].cross(w.I_W[bu] * w.omega[bu]);
    for (int a = 0; a < k; ++a) w.c_s(cols[static_cast<std::size_t>(a)]) += J.col(a).dot(f);
  }
  w.M_s.triangularView<Eigen::StrictlyLower>() = w.M_s.transpose();

  // EE Jacobian (eq. 11) and J̇_e v.
  w.Je_s.setZero();
  baseColumns(w.Je_s.leftCols<6>(), d.p_WE, s.p_WB);
  for (int j = 0; j < nm; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    w.Je_s.col(6 + nr + j).head<3>() = w.z[ju].cross(d.p_WE - w.o[ju]);
    w.Je_s.col(6 + nr + j).tail<3>() = w.z[ju];
  }
  const auto last = static_cast<std::size_t>(w.nb - 1);
  const auto lu = static_cast<std::size_t>(nm - 1);
  const Vector3d rE = d.p_WE - w.o[lu];
  const Vector3d& wN = w.omega[last];
  w.Jdv_s.head<3>() = w.a_o[lu] + w.alpha0[last].cross(rE) + wN.cross(wN.cross(rE));
  w.Jdv_s.tail<3>() = w.alpha0[last];

  // Restriction to the model's coordinates: M_q = Sᵀ M_s S, c_q = Sᵀ c_s, task rows (v_x, v_y, ω_z) in the plane.
  const int nv = m.nv();
  if (m.dimension() == Dimension::Spatial) {
    d.M_q = w.M_s;
    d.c_q = w.c_s;
    d.J_e = w.Je_s;
    d.Jdot_e_v = w.Jdv_s;
  } else {
    static constexpr int kPlanarTaskRows[3] = {0, 1, 5};
    for (int a = 0; a < nv; ++a) {
      const int ia = w.idx[static_cast<std::size_t>(a)];
      d.c_q(a) = w.c_s(ia);
      for (int c = 0; c < nv; ++c) d.M_q(a, c) = w.M_s(ia, w.idx[static_cast<std::size_t>(c)]);
      for (int r = 0; r < 3; ++r) d.J_e(r, a) = w.Je_s(kPlanarTaskRows[r], ia);
    }
    for (int r = 0; r < 3; ++r) d.Jdot_e_v(r) = w.Jdv_s(kPlanarTaskRows[r]);
  }
}

// ----------------------------------------------------------------------------------------------------------
// Reduced Euler-angle form (eqs. 12–37), docs/model.md.

namespace {

void requireReducible(const Model& m) {
  if (m.nJoints() < m.nTask())
    throw std::invalid_argument("computeReduced: the arm needs at least as many joints as EE task coordinates");
}

// The paper's route, eqs. (13)–(28): Cartesian form, then elimination of u = [v_b, q̇_rw] by the Schur
// complement. Leaves M̄ in d.M_bar_star and c̄, J̄cᵀ, J̄eᵀ in the workspace.
void reduceViaCartesian(const Model& m, Data& d) {
  Data::Work& w = *d.work;
  const int nl = m.nLinear(), nr = m.nWheels(), nt = m.nTask(), nm = m.nJoints();
  const int nu = nl + nr, nc = m.nControlled(), nact = m.nActuators();

  // eq. (13)–(14): J_x, rows reordered to [v_b, q̇_rw | ω_b, v_e, ω_e]; J̇_x v has only the EE rows.
  w.Jx.bottomRows(nt) = d.J_e;
  w.Jdx.tail(nt) = d.Jdot_e_v;

  // G = J_x^# with M_x = G^T M G: J_x⁻¹ when square (eqs. 16–19), the dynamically consistent
  // M⁻¹ J_xᵀ M_x with M_x = (J_x M⁻¹ J_xᵀ)⁻¹ when redundant (eqs. 20–21, 23).
  if (nm == nt) {
    w.lu_Jx.compute(w.Jx);
    w.G = w.lu_Jx.inverse();                                 // eq. (16): J_x⁻¹
    w.MG.noalias() = d.M_q * w.G;
    w.Mx.noalias() = w.G.transpose() * w.MG;                 // eq. (16)
  } else {
    w.llt_M.compute(d.M_q);
    w.Minv_JxT = w.Jx.transpose();
    w.llt_M.solveInPlace(w.Minv_JxT);                        // M⁻¹ J_xᵀ
    w.Lambda.noalias() = w.Jx * w.Minv_JxT;
    w.llt_Lambda.compute(w.Lambda);
    w.Mx.setIdentity();
    w.llt_Lambda.solveInPlace(w.Mx);                         // eq. (20)
    w.G.noalias() = w.Minv_JxT * w.Mx;
  }
  w.Mx = 0.5 * (w.Mx + w.Mx.transpose()).eval();
  // eq. (17)/(21): c_x = Gᵀ c_q − M_x J̇_x v; eq. (18)/(22), (19)/(23): J_{c,x}ᵀ = Gᵀ J_cᵀ, J_{e,x}ᵀ = Gᵀ J_eᵀ.
  // (J_cᵀ selects the actuated rows [q̇_rw, q̇] = the last nact coordinates; the M-weighted inverse is used for
  // J_{c,x} too, where eq. (22) prints the unweighted one: only the weighted one gives the exact x dynamics.)
  w.cx.noalias() = w.G.transpose() * d.c_q;
  w.cx.noalias() -= w.Mx * w.Jdx;
  w.Jcx_T = w.G.bottomRows(nact).transpose();
  w.Jex_T.noalias() = w.G.transpose() * d.J_e.transpose();

  // eqs. (25)–(28), general form: eliminate u = [v_b, q̇_rw] from M_x v̇_x + c_x = J_{c,x}ᵀ Q_c + J_{e,x}ᵀ F.
  w.llt_Muu.compute(w.Mx.topLeftCorner(nu, nu));
  w.K_T = w.Mx.topRightCorner(nu, nc);
  w.llt_Muu.solveInPlace(w.K_T);                             // M_uu⁻¹ M_uc
  // M̄ is kept in M_bar_star until the Euler-angle step.
  d.M_bar_star = w.Mx.bottomRightCorner(nc, nc);
  d.M_bar_star.noalias() -= w.K_T.transpose() * w.Mx.topRightCorner(nu, nc);  // M̄ = M_cc − M_cu M_uu⁻¹ M_uc
  d.M_bar_star = 0.5 * (d.M_bar_star + d.M_bar_star.transpose()).eval();
  w.cbar = w.cx.tail(nc);
  w.cbar.noalias() -= w.K_T.transpose() * w.cx.head(nu);                      // c̄ (eq. 28, general)
  w.Jbar_c = w.Jcx_T.bottomRows(nc);
  w.Jbar_c.noalias() -= w.K_T.transpose() * w.Jcx_T.topRows(nu);
  w.Jbar_e = w.Jex_T.bottomRows(nc);
  w.Jbar_e.noalias() -= w.K_T.transpose() * w.Jex_T.topRows(nu);
}

// The same reduced dynamics by the direct route (docs/model.md): with J_c the rows of J_x for the controlled
// coordinates (ω_b and J_e), v̇_c = J_c M⁻¹ (Q − c) + J̇_c v exactly, so M̄ = (J_c M⁻¹ J_cᵀ)⁻¹ (the Schur
// complement M_cc − M_cu M_uu⁻¹ M_uc of M_x = (J_x M⁻¹ J_xᵀ)⁻¹ by the block-inverse identity),
// c̄ = M̄ (J_c M⁻¹ c − J̇_c v), J̄cᵀ = M̄ J_c M⁻¹ B = M̄ (rows B of M⁻¹ J_cᵀ)ᵀ with B the actuated
// columns [q̇_rw, q̇] of the identity, and J̄eᵀ = M̄ J_c M⁻¹ J_eᵀ = [0; I] because J_e is
// a block of J_c. Identical to reduceViaCartesian for square and redundant arms; cheaper (no n × n inverse).
void reduceDirect(const Model& m, Data& d) {
  Data::Work& w = *d.work;
  const int nt = m.nTask(), nact = m.nActuators();
  w.Jc.bottomRows(nt) = d.J_e;                               // the ω_b rows are constant (set in Data)
  w.llt_M.compute(d.M_q);
  w.A = w.Jc.transpose();
  w.llt_M.solveInPlace(w.A);                                 // A = M⁻¹ J_cᵀ
  w.Lambda_c.noalias() = w.Jc.lazyProduct(w.A);              // Λ_c = J_c M⁻¹ J_cᵀ
  w.llt_Lambda_c.compute(w.Lambda_c);
  d.M_bar_star.setIdentity();
  w.llt_Lambda_c.solveInPlace(d.M_bar_star);                 // M̄ = Λ_c⁻¹
  d.M_bar_star = 0.5 * (d.M_bar_star + d.M_bar_star.transpose()).eval();
  w.y = d.c_q;
  w.llt_M.solveInPlace(w.y);                                 // M⁻¹ c
  w.tmp_c.noalias() = w.Jc.lazyProduct(w.y);
  w.tmp_c.tail(nt) -= d.Jdot_e_v;                            // J_c M⁻¹ c − J̇_c v (ω_b rows: J̇ = 0)
  w.cbar.noalias() = d.M_bar_star.lazyProduct(w.tmp_c);
  w.Jbar_c.noalias() = d.M_bar_star.lazyProduct(w.A.bottomRows(nact).transpose());
  w.Jbar_e.setZero();
  w.Jbar_e.bottomRows(nt).setIdentity();
}

// Euler-angle form (eqs. 31–37) from M̄ (in d.M_bar_star), c̄, J̄cᵀ, J̄eᵀ.
void eulerForm(const Model& m, Data& d, const State& s) {
  Data::Work& w = *d.work;
  const int nl = m.nLinear(), na = m.nAngular(), nr = m.nWheels(), nm = m.nJoints();
  // Euler angles and rates (eqs. 31–33): v_cont = E* v̄_cont.
  if (m.dimension() == Dimension::Planar) {
    w.v_q(0) = s.v_WB.x();
    w.v_q(1) = s.v_WB.y();
    w.v_q(2) = s.omega_W.z();
  } else {
    w.v_q.head<3>() = s.v_WB;
    w.v_q.segment<3>(3) = s.omega_W;
  }
  w.v_q.segment(m.nBase(), nr) = s.qd_rw;
  w.v_q.tail(nm) = s.qd;
  w.v_task.noalias() = d.J_e * w.v_q;
  const Matrix3d& R_WB = w.T_WB.linear();
  const Matrix3d& R_WE = d.T_WE.linear();
  w.Estar.setIdentity();
  w.Edstar.setZero();
  if (m.dimension() == Dimension::Planar) {
    d.theta_b(0) = std::atan2(R_WB(1, 0), R_WB(0, 0));
    d.theta_e(0) = d.ee_angle_rad;
    d.theta_b_dot(0) = s.omega_W.z();
    d.theta_e_dot(0) = w.v_task(2);
  } else {
    const Vector3d tb = eulerZyx(R_WB), te = eulerZyx(R_WE);
    const Matrix3d Eb = eulerRateMatrix(tb), Ee = eulerRateMatrix(te);
    const Vector3d tbd = Eb.partialPivLu().solve(s.omega_W);
    const Vector3d ted = Ee.partialPivLu().solve(Vector3d(w.v_task.tail<3>()));
    d.theta_b = tb;
    d.theta_e = te;
    d.theta_b_dot = tbd;
    d.theta_e_dot = ted;
    w.Estar.topLeftCorner<3, 3>() = Eb;
    w.Estar.bottomRightCorner<3, 3>() = Ee;
    w.Edstar.topLeftCorner<3, 3>() = eulerRateMatrixDot(tb, tbd);
    w.Edstar.bottomRightCorner<3, 3>() = eulerRateMatrixDot(te, ted);
  }
  w.vbar.head(na) = d.theta_b_dot;
  w.vbar.segment(na, nl) = w.v_task.head(nl);
  w.vbar.tail(na) = d.theta_e_dot;

  // eqs. (35)–(37), (36) corrected: c̄* = E*ᵀ c̄ + E*ᵀ M̄ Ė* v̄_cont.
  w.tmp_c.noalias() = w.Edstar * w.vbar;
  w.cbar.noalias() += d.M_bar_star * w.tmp_c;
  d.c_bar_star.noalias() = w.Estar.transpose() * w.cbar;
  w.EtM.noalias() = w.Estar.transpose() * d.M_bar_star;
  d.M_bar_star.noalias() = w.EtM * w.Estar;
  d.M_bar_star = 0.5 * (d.M_bar_star + d.M_bar_star.transpose()).eval();
  d.Jc_bar_star_T.noalias() = w.Estar.transpose() * w.Jbar_c;
  d.Je_bar_star_T.noalias() = w.Estar.transpose() * w.Jbar_e;
}

}  // namespace

void computeReduced(const Model& m, Data& d, const State& s) {
  requireReducible(m);
  computeDynamics(m, d, s);
  reduceDirect(m, d);
  eulerForm(m, d, s);
}

void computeReducedViaCartesian(const Model& m, Data& d, const State& s) {
  requireReducible(m);
  computeDynamics(m, d, s);
  reduceViaCartesian(m, d);
  eulerForm(m, d, s);
}

// ----------------------------------------------------------------------------------------------------------
// Forward dynamics, momentum, energy.

VectorXd forwardDynamics(const Model& m, Data& d, const State& s, const VectorXd& tau_rw, const VectorXd& tau,
                         const VectorXd& F_ext) {
  (void)s;
  if (tau_rw.size() != m.nWheels() || tau.size() != m.nJoints() || (F_ext.size() != 0 && F_ext.size() != m.nTask()))
    throw std::invalid_argument("forwardDynamics: tau_rw needs N_rw, tau N_m and F_ext nTask (or 0) entries");
  VectorXd Q = -d.c_q;
  Q.segment(m.nBase(), m.nWheels()) += tau_rw;
  Q.tail(m.nJoints()) += tau;
  if (F_ext.size() != 0) Q.noalias() += d.J_e.transpose() * F_ext;  // eq. (6)
  d.work->ldlt_M.compute(d.M_q);
  return d.work->ldlt_M.solve(Q);
}

Momentum momentum(const Model& m, Data& d, const State& s) {
  poses(m, d, s);
  velocities(m, d, s);
  const Data::Work& w = *d.work;
  Momentum h;
  for (int b = 0; b < w.nb; ++b) {
    const auto bu = static_cast<std::size_t>(b);
    const Vector3d p = w.mass[bu] * w.v_com[bu];
    h.linear_Ns += p;
    h.angular_Nms += w.p_com[bu].cross(p) + w.I_W[bu] * w.omega[bu];
  }
  return h;
}

double kineticEnergy(const Model& m, Data& d, const State& s) {
  poses(m, d, s);
  velocities(m, d, s);
  const Data::Work& w = *d.work;
  double T = 0;
  for (int b = 0; b < w.nb; ++b) {
    const auto bu = static_cast<std::size_t>(b);
    T += 0.5 * w.mass[bu] * w.v_com[bu].squaredNorm() + 0.5 * w.omega[bu].dot(w.I_W[bu] * w.omega[bu]);
  }
  return T;
}

}  // namespace ccsim::model
