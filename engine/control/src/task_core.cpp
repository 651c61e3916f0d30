#include "ccsim/control/task_core.hpp"

#include <cmath>

namespace ccsim::control {

void measuredTaskCoordinates(const model::Model& m, const model::Data& d, const Eigen::VectorXd& v_q,
                             Eigen::VectorXd& z, Eigen::VectorXd& z_dot) {
  const int na = m.nAngular(), nl = m.nLinear();
  z.head(na) = d.theta_b;
  z.segment(na, nl) = d.p_WE.head(nl);
  z.tail(na) = d.theta_e;
  z_dot.head(na) = d.theta_b_dot;
  z_dot.segment(na, nl).noalias() = d.J_e.topRows(nl) * v_q;
  z_dot.tail(na) = d.theta_e_dot;
}

TaskCore::TaskCore(const model::Model& m)
    : na_(m.nAngular()), nl_(m.nLinear()), nt_(m.nTask()), nc_(m.nControlled()), alloc_(m, {}) {
  for (Eigen::VectorXd* v : {&e_, &e_dot_, &u_, &q_contr_}) v->setZero(nc_);
}

void TaskCore::law(const model::Data& d, const Eigen::Ref<const Eigen::VectorXd>& z,
                   const Eigen::Ref<const Eigen::VectorXd>& z_dot, const Eigen::Ref<const Eigen::VectorXd>& z_d,
                   const Eigen::Ref<const Eigen::VectorXd>& z_d_dot, const Eigen::Ref<const Eigen::VectorXd>& z_d_ddot,
                   const ImpedanceGains& attitude, const ImpedanceGains& ee,
                   const Eigen::Ref<const Eigen::VectorXd>& F_ext, const Eigen::Ref<const Eigen::VectorXd>& F_des,
                   bool force_feedback, ForceCompensation compensation) {
  // e, ė (eq. 45), the angles on the short way round.
  e_ = z - z_d;
  for (int i = 0; i < na_; ++i) {
    e_(i) = std::remainder(e_(i), 2 * M_PI);
    e_(na_ + nl_ + i) = std::remainder(e_(na_ + nl_ + i), 2 * M_PI);
  }
  e_dot_ = z_dot - z_d_dot;

  // u (eqs. 40, 82, 86): the attitude rows, then the EE rows with the force terms.
  for (int i = 0; i < na_; ++i)
    u_(i) = z_d_ddot(i) + (-attitude.k_d * e_dot_(i) - attitude.k_p * e_(i)) / attitude.m_d;
  for (int i = 0; i < nt_; ++i) {
    const int k = na_ + i;
    const double f_term = force_feedback ? (-F_ext(i) + F_des(i)) : 0.0;
    u_(k) = z_d_ddot(k) + (-ee.k_d * e_dot_(k) - ee.k_p * e_(k) + f_term) / ee.m_d;
  }

  // Q_contr = M̄* u + c̄* ± J̄e*ᵀ F_ext (eq. 38; F_ext here is the force on the target).
  q_contr_.noalias() = d.M_bar_star * u_;
  q_contr_ += d.c_bar_star;
  if (force_feedback && compensation == ForceCompensation::Cancel) q_contr_.noalias() += d.Je_bar_star_T * F_ext;
  if (force_feedback && compensation == ForceCompensation::Literal) q_contr_.noalias() -= d.Je_bar_star_T * F_ext;
}

void TaskCore::allocate(const model::Data& d, bool spacecraft_tick) {
  alloc_.solve(d.Jc_bar_star_T, q_contr_, spacecraft_tick);
}

}  // namespace ccsim::control
