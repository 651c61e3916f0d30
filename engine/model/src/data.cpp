// The workspace, sized once per model: no allocation per evaluation.
#include "detail.hpp"

namespace ccsim::model {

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

}  // namespace ccsim::model
