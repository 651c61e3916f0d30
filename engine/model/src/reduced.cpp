// The reduced Euler-angle form (eqs. 12–37), docs/model.md.
#include "detail.hpp"

namespace ccsim::model {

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
    const Vector3d tb = detail::eulerZyx(R_WB), te = detail::eulerZyx(R_WE);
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

void computeReducedTwist(const Model& m, Data& d, const State& s) {
  requireReducible(m);
  computeDynamics(m, d, s);
  reduceDirect(m, d);
  // Eq. 26 as it stands, before the Euler step: E* = I, Ė* = 0 (M̄ is already in M_bar_star).
  Data::Work& w = *d.work;
  d.c_bar_star = w.cbar;
  d.Jc_bar_star_T = w.Jbar_c;
  d.Je_bar_star_T = w.Jbar_e;
}

void computeReducedViaCartesian(const Model& m, Data& d, const State& s) {
  requireReducible(m);
  computeDynamics(m, d, s);
  reduceViaCartesian(m, d);
  eulerForm(m, d, s);
}

}  // namespace ccsim::model
