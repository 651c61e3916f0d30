// The dimension-generic task-space core (task_core.hpp) on spatial systems, with the controller's own model as
// the plant (no Bullet, no sampling): a 3D base with four wheels in a pyramid and a 6- or 7-joint arm
// (tests/model/model_fixtures.hpp). RK4 on the model's forwardDynamics with quaternion base kinematics; the law
// is evaluated at every RK4 stage (continuous feedback), so what is left of eq. 50 is RK4's and rounding error.
#include <gtest/gtest.h>

#include <cmath>

#include "../model/model_fixtures.hpp"
#include "ccsim/control/gains.hpp"
#include "ccsim/control/task_core.hpp"

using namespace ccsim;

namespace {

// y = [p_WB (3), q_WB (w, x, y, z), q_rw, q, v_q].
struct SpatialPlant {
  explicit SpatialPlant(const model::Model& model) : m(model), d_law(model), d_plant(model), core(model) {}

  const model::Model& m;
  model::Data d_law, d_plant;
  control::TaskCore core;
  control::ImpedanceGains attitude, ee;
  Eigen::VectorXd z_d, zero;

  int size() const { return 7 + m.nWheels() + m.nJoints() + m.nv(); }

  Eigen::VectorXd pack(const model::State& s) const {
    Eigen::VectorXd y(size());
    y << s.p_WB, s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.q_rw, s.q, s.velocity(m);
    return y;
  }

  model::State unpack(const Eigen::VectorXd& y) const {
    const int nw = m.nWheels(), nj = m.nJoints();
    model::State s;
    s.p_WB = y.head<3>();
    s.q_WB = Eigen::Quaterniond(y(3), y(4), y(5), y(6)).normalized();
    s.q_rw = y.segment(7, nw);
    s.q = y.segment(7 + nw, nj);
    s.qd_rw.setZero(nw);
    s.qd.setZero(nj);
    s.setVelocity(m, y.tail(m.nv()));
    return s;
  }

  // The law at the (exactly measured) state: computeReduced, z and ż, e, u, Q_contr, Q_c.
  void law(const model::State& s, Eigen::VectorXd& z, Eigen::VectorXd& z_dot) {
    model::computeReduced(m, d_law, s);
    control::measuredTaskCoordinates(m, d_law, s.velocity(m), z, z_dot);
    core.law(d_law, z, z_dot, z_d, zero, zero, attitude, ee, Eigen::VectorXd::Zero(m.nTask()),
             Eigen::VectorXd::Zero(m.nTask()), true, control::ForceCompensation::Cancel);
    core.allocate(d_law, true);
  }

  Eigen::VectorXd deriv(const Eigen::VectorXd& y) {
    const model::State s = unpack(y);
    Eigen::VectorXd z(m.nControlled()), z_dot(m.nControlled());
    law(s, z, z_dot);
    const int nw = m.nWheels(), nj = m.nJoints();
    model::computeDynamics(m, d_plant, s);
    const Eigen::VectorXd acc = model::forwardDynamics(m, d_plant, s, core.qC().head(nw), core.qC().tail(nj),
                                                       Eigen::VectorXd());
    // q̇ = ½ [0, ω_W] ⊗ q for the world-frame angular velocity.
    const Eigen::Vector3d w = s.omega_W, v(y(4), y(5), y(6));
    const double qw = y(3);
    Eigen::VectorXd dy(size());
    dy << s.v_WB, -0.5 * w.dot(v), 0.5 * (qw * w + w.cross(v)), s.qd_rw, s.qd, acc;
    return dy;
  }

  void step(Eigen::VectorXd& y, double dt) {
    const Eigen::VectorXd k1 = deriv(y);
    const Eigen::VectorXd k2 = deriv(y + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = deriv(y + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = deriv(y + dt * k3);
    y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    y.segment<4>(3).normalize();
  }
};

struct Result {
  double worst_attitude = 0, worst_ee = 0, max_pitch_deg = 0;
};

// Free space, desired path at rest at the initial pose, non-zero initial rates: e(0) = 0, ė(0) = ż(0), so
// eq. 50 with ζ = 1 gives e_i(t) = ė_i(0) t exp(−ω_n t) on every controlled coordinate.
Result runFreeSpace(int n_joints) {
  const model::Model m = model::Model::build(model::test::spatialArm(n_joints));
  SpatialPlant p(m);
  const double wn_b = 0.6, wn_e = 0.8;
  p.attitude = control::pdGains(1.0, wn_b);
  p.ee = control::freeSpaceGains(1.0, wn_e, 2.0);

  model::State s;
  s.p_WB = Eigen::Vector3d(0.1, -0.2, 0.3);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  s.v_WB = Eigen::Vector3d(0.002, -0.001, 0.0015);
  s.omega_W = Eigen::Vector3d(0.01, -0.02, 0.015);
  s.q_rw = Eigen::VectorXd::LinSpaced(4, 0.1, 0.7);
  s.qd_rw = (Eigen::VectorXd(4) << 1.0, -0.5, 0.8, 0.3).finished();
  s.q.resize(n_joints);
  s.qd.resize(n_joints);
  for (int j = 0; j < n_joints; ++j) {
    s.q(j) = (j % 2 == 0 ? 0.4 : -0.6) + 0.05 * j;
    s.qd(j) = (j % 3 == 0 ? 0.04 : (j % 3 == 1 ? -0.03 : 0.05));
  }

  const int nc = m.nControlled(), na = m.nAngular();
  Eigen::VectorXd z(nc), z_dot(nc);
  model::Data d0(m);
  model::computeReduced(m, d0, s);
  control::measuredTaskCoordinates(m, d0, s.velocity(m), z, z_dot);
  p.z_d = z;  // the path at rest at the initial pose
  p.zero = Eigen::VectorXd::Zero(nc);
  const Eigen::VectorXd edot0 = z_dot;
  Eigen::VectorXd wn(nc);
  wn.setConstant(wn_e);
  wn.head(na).setConstant(wn_b);

  Result out;
  Eigen::VectorXd y = p.pack(s);
  const double dt = 1e-3;
  for (int k = 0; k < 10000; ++k) {  // 10 s
    p.step(y, dt);
    if ((k + 1) % 250 != 0) continue;
    const double t = (k + 1) * dt;
    p.law(p.unpack(y), z, z_dot);
    const Eigen::VectorXd& e = p.core.e();
    out.max_pitch_deg = std::max({out.max_pitch_deg, std::fabs(z(1)) * 180 / M_PI, std::fabs(z(nc - 2)) * 180 / M_PI});
    for (int i = 0; i < nc; ++i) {
      const double expected = edot0(i) * t * std::exp(-wn(i) * t);
      const double peak = std::fabs(edot0(i)) / (wn(i) * std::exp(1.0));
      const double rel = std::fabs(e(i) - expected) / peak;
      (i < na ? out.worst_attitude : out.worst_ee) = std::max(i < na ? out.worst_attitude : out.worst_ee, rel);
    }
  }
  return out;
}

void check(int n_joints) {
  const Result r = runFreeSpace(n_joints);
  ::testing::Test::RecordProperty("worst_attitude_rel_peak", model::test::sci(r.worst_attitude));
  ::testing::Test::RecordProperty("worst_ee_rel_peak", model::test::sci(r.worst_ee));
  ::testing::Test::RecordProperty("max_euler_pitch_deg", model::test::sci(r.max_pitch_deg));
  std::printf("%d joints: worst |e - e_designed| / peak: attitude %.3g, EE %.3g; max Euler pitch %.1f deg\n",
              n_joints, r.worst_attitude, r.worst_ee, r.max_pitch_deg);
  // Away from the Euler singularity (E⁻¹ and Ė stay bounded).
  EXPECT_LT(r.max_pitch_deg, 70.0);
  // RK4 at dt = 1e-3 s against closed-loop dynamics at ω_n ≤ 0.8 rad/s and rates ≤ ~1 rad/s (the wheels):
  // the local error ~(ω dt)^5 and its 10 s accumulation are many orders below 1e-6 of the peak; rounding in
  // M̄*, c̄* and the allocation (~1e-12 relative here, docs/model.md) is too. 1e-6 is the acceptance bound.
  EXPECT_LT(r.worst_attitude, 1e-6);
  EXPECT_LT(r.worst_ee, 1e-6);
}

}  // namespace

TEST(SpatialTaskCore, SixJointArmFourWheelsFreeSpaceErrorsFollowEq50) {
  // 4 wheels + 6 joints = 10 actuators for 9 controlled coordinates: minimum-norm allocation (the wheel
  // pyramid is redundant for the 3 attitude coordinates).
  check(6);
}

TEST(SpatialTaskCore, SevenJointRedundantArmFourWheelsFreeSpaceErrorsFollowEq50) {
  // 4 wheels + 7 joints = 11 actuators for 9 controlled coordinates: minimum-norm allocation. The arm's
  // null-space (self-)motion and the wheels' internal momentum exchange are not controlled; the task errors are
  // still exactly eq. 50.
  check(7);
}

TEST(SpatialTaskCore, PlanarAndSpatialShareTheCoreSizes) {
  const model::Model spatial = model::Model::build(model::test::spatialArm(7));
  const model::Model planar = model::Model::build(model::test::tableOne());
  control::TaskCore a(spatial), b(planar);
  EXPECT_EQ(a.e().size(), 9);
  EXPECT_EQ(a.qC().size(), 11);
  EXPECT_EQ(b.e().size(), 4);
  EXPECT_EQ(b.qC().size(), 4);
}
