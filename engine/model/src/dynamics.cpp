// The joint-space dynamics M_q, c_q, J_e (eq. 3) by body Jacobians, and the forward dynamics.
#include "detail.hpp"

namespace ccsim::model {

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

}  // namespace ccsim::model
