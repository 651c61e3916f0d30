// The model's own forward dynamics, integrated with RK4, conserves momentum under internal torques and
// balances energy against the work of those torques.
#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"

using namespace ccsim::model;
using namespace ccsim::model::test;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

// y = [p_WB (3), q_WB (w, x, y, z), v_q (nv), q_rw, q].
struct Integrator {
  const Model& m;
  Data d;
  VectorXd tau_rw, tau;

  State unpack(const VectorXd& y) const {
    State s;
    s.p_WB = y.head<3>();
    s.q_WB = Eigen::Quaterniond(y(3), y(4), y(5), y(6));
    s.q_rw.setZero(m.nWheels());
    s.qd_rw.setZero(m.nWheels());
    s.q.setZero(m.nJoints());
    s.qd.setZero(m.nJoints());
    s.setVelocity(m, y.segment(7, m.nv()));
    s.q_rw = y.segment(7 + m.nv(), m.nWheels());
    s.q = y.tail(m.nJoints());
    return s;
  }

  VectorXd pack(const State& s) const {
    VectorXd y(7 + m.nv() + m.nWheels() + m.nJoints());
    y << s.p_WB, s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.velocity(m), s.q_rw, s.q;
    return y;
  }

  VectorXd derivative(const VectorXd& y) {
    const State s = unpack(y);
    computeDynamics(m, d, s);
    VectorXd yd(y.size());
    yd.head<3>() = s.v_WB;
    // Quaternion kinematics with ω in W: q̇ = ½ [0, ω] ⊗ q.
    const Eigen::Quaterniond w(0, s.omega_W.x(), s.omega_W.y(), s.omega_W.z());
    const Eigen::Quaterniond qd = w * s.q_WB;
    yd.segment<4>(3) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
    yd.segment(7, m.nv()) = forwardDynamics(m, d, s, tau_rw, tau, VectorXd());
    yd.segment(7 + m.nv(), m.nWheels()) = s.qd_rw;
    yd.tail(m.nJoints()) = s.qd;
    return yd;
  }

  VectorXd step(const VectorXd& y, double h) {
    const VectorXd k1 = derivative(y);
    const VectorXd k2 = derivative(y + 0.5 * h * k1);
    const VectorXd k3 = derivative(y + 0.5 * h * k2);
    const VectorXd k4 = derivative(y + h * k3);
    VectorXd yn = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    yn.segment<4>(3).normalize();
    return yn;
  }
};

struct Drift {
  double linear = 0, angular = 0, energy = 0;
};

Drift integrate(const Description& desc, const State& s0, const VectorXd& tau_rw, const VectorXd& tau, double T,
                double h) {
  const Model m = Model::build(desc);
  Integrator in{m, Data(m), tau_rw, tau};
  Data d(m);
  const Momentum h0 = momentum(m, d, s0);
  const double E0 = kineticEnergy(m, d, s0);
  VectorXd y = in.pack(s0);
  Drift drift;
  const long n = std::lround(T / h);
  double E_scale = E0;
  for (long k = 0; k < n; ++k) {
    y = in.step(y, h);
    const State s = in.unpack(y);
    const Momentum hk = momentum(m, d, s);
    drift.linear = std::max(drift.linear, (hk.linear_Ns - h0.linear_Ns).norm() / h0.linear_Ns.norm());
    drift.angular = std::max(drift.angular, (hk.angular_Nms - h0.angular_Nms).norm() / h0.angular_Nms.norm());
    // Work of internal torques on the relative rates: W = τᵀ Δq + τ_rwᵀ Δq_rw (constant torques).
    const double W = tau.dot(s.q - s0.q) + tau_rw.dot(s.q_rw - s0.q_rw);
    const double E = kineticEnergy(m, d, s);
    E_scale = std::max(E_scale, E);
    drift.energy = std::max(drift.energy, std::fabs(E - E0 - W) / E_scale);
  }
  return drift;
}

}  // namespace

// h = 1e-3 s: the fastest motions are ~3 rad/s (wheels, joints after 30 s of constant torque), so RK4's
// local error ~(ω h)⁵ ≈ 2e-13 per step and ~1e-9 over 3e4 steps at worst; momentum and energy are only
// disturbed by that truncation and by rounding (~3e4 · ε), well under the 1e-9 relative bound.
TEST(ModelConservation, PlanarMomentumConservedOverThirtySeconds) {
  const Model m = Model::build(tableOne());
  VectorXd q(3), qd(3);
  q << -1.0, -1.0, 2.0;
  qd << 0.1, -0.2, 0.3;
  const State s0 = State::planar(0.1, -0.2, 0.3, 0.02, -0.01, 0.05, VectorXd::Constant(1, 0.5),
                                 VectorXd::Constant(1, 2.0), q, qd);
  VectorXd tau(3);
  tau << 0.002, -0.001, 0.0005;
  const Drift dr = integrate(tableOne(), s0, VectorXd::Constant(1, 0.001), tau, 30.0, 1e-3);
  EXPECT_LT(dr.linear, 1e-9);
  EXPECT_LT(dr.angular, 1e-9);
  EXPECT_LT(dr.energy, 1e-9);
  RecordProperty("planar_linear", sci(dr.linear));
  RecordProperty("planar_angular", sci(dr.angular));
  RecordProperty("planar_energy", sci(dr.energy));
  std::printf("planar drift: linear %.3g angular %.3g energy %.3g\n", dr.linear, dr.angular, dr.energy);
}

TEST(ModelConservation, SpatialMomentumConservedOverThirtySeconds) {
  const Description desc = spatialArm(7);
  const Model m = Model::build(desc);
  std::mt19937 rng(53);
  State s0 = randomState(m, rng, 0.3);
  VectorXd tau_rw(4), tau(7);
  tau_rw << 0.002, -0.001, 0.0015, -0.002;
  tau << 0.01, -0.01, 0.005, 0.003, -0.002, 0.001, 0.001;
  const Drift dr = integrate(desc, s0, tau_rw, tau, 30.0, 1e-3);
  EXPECT_LT(dr.linear, 1e-9);
  EXPECT_LT(dr.angular, 1e-9);
  EXPECT_LT(dr.energy, 1e-9);
  RecordProperty("spatial_linear", sci(dr.linear));
  RecordProperty("spatial_angular", sci(dr.angular));
  RecordProperty("spatial_energy", sci(dr.energy));
  std::printf("spatial drift: linear %.3g angular %.3g energy %.3g\n", dr.linear, dr.angular, dr.energy);
}
