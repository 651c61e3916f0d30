// Kinematics: the poses, velocities and velocity-product accelerations of every body.
#include "detail.hpp"

namespace ccsim::model {

Eigen::Vector3d eulerZyx(const Eigen::Matrix3d& R) { return detail::eulerZyx(R); }
Eigen::Matrix3d rotationZyx(const Eigen::Vector3d& e) {
  return (Eigen::AngleAxisd(e(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(e(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
Eigen::Vector3d eulerZyxRates(const Eigen::Vector3d& euler, const Eigen::Vector3d& omega_W) {
  return detail::eulerRateMatrix(euler).partialPivLu().solve(omega_W);
}

void detail::checkState(const Model& m, const State& s) {
  if (s.q.size() != m.nJoints() || s.qd.size() != m.nJoints() || s.q_rw.size() != m.nWheels() ||
      s.qd_rw.size() != m.nWheels())
    throw std::invalid_argument("model: state sizes do not match the model (q, qd: N_m; q_rw, qd_rw: N_rw)");
}

// Poses of every body, CoMs and world-frame inertias.
void detail::poses(const Model& m, Data& d, const State& s) {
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
void detail::velocities(const Model& m, Data& d, const State& s) {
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

void forwardKinematics(const Model& m, Data& d, const State& s) { poses(m, d, s); }

}  // namespace ccsim::model
