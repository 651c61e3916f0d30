// Joint-space model against truth from outside the algorithms: closed-form Table I kinematics, body-by-body
// energy and momentum, finite differences of forward kinematics and of M_q, and the planar/spatial agreement.
#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"

using namespace ccsim::model;
using namespace ccsim::model::test;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

struct Case {
  const char* name;
  Description d;
};

std::vector<Case> allCases() {
  Description planar_as_spatial = tableOne();
  planar_as_spatial.dimension = Dimension::Spatial;
  return {{"planar Table I", tableOne()},
          {"Table I as spatial", planar_as_spatial},
          {"spatial 6 joints", spatialArm(6)},
          {"spatial 7 joints", spatialArm(7)}};
}

// Every body as the test sees it from forward kinematics alone: CoM, orientation, mass, body-frame inertia.
struct Body {
  Vector3d p;
  Eigen::Matrix3d R;
  double m;
  Eigen::Matrix3d I_body;
};

std::vector<Body> bodies(const Model& model, Data& data, const State& s) {
  forwardKinematics(model, data, s);
  const Description& d = model.description();
  std::vector<Body> b;
  b.push_back({s.p_WB, s.q_WB.toRotationMatrix(), d.base.mass_kg, d.base.inertia_kgm2});
  for (int k = 0; k < model.nWheels(); ++k) {
    const auto& w = d.wheels[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d I = w.transverse_inertia_kgm2 * Eigen::Matrix3d::Identity() +
                              (w.spin_inertia_kgm2 - w.transverse_inertia_kgm2) * w.axis_B * w.axis_B.transpose();
    const auto& T = data.T_WW[static_cast<std::size_t>(k)];
    b.push_back({T.translation(), T.linear(), w.mass_kg, I});
  }
  for (int i = 0; i < model.nJoints(); ++i) {
    const auto& l = d.links[static_cast<std::size_t>(i)];
    const auto& T = data.T_WL[static_cast<std::size_t>(i)];
    b.push_back({T * l.inertia.com_m, T.linear(), l.inertia.mass_kg, l.inertia.inertia_kgm2});
  }
  return b;
}

// Inertia-matrix-free truth for M_q and c_q (Jourdain / virtual power with body Jacobians taken by central
// differences of the bodies' poses along unit generalized velocities, and velocity-product accelerations by
// second differences of the poses along the constant-v_q motion).
void fdMassAndBias(const Model& m, const State& s, MatrixXd& M, VectorXd& c) {
  Data data(m);
  const int nv = m.nv();
  const auto b0 = bodies(m, data, s);
  const std::size_t nb = b0.size();
  std::vector<MatrixXd> J(nb, MatrixXd::Zero(6, nv));
  const double h = 1e-6;  // first derivatives: truncation ~h² ≈ 1e-12, rounding ~ε/h ≈ 1e-10
  for (int k = 0; k < nv; ++k) {
    VectorXd e = VectorXd::Zero(nv);
    e(k) = 1;
    const auto bp = bodies(m, data, advance(m, s, e, h));
    const auto bm = bodies(m, data, advance(m, s, e, -h));
    for (std::size_t i = 0; i < nb; ++i) {
      J[i].block(0, k, 3, 1) = (bp[i].p - bm[i].p) / (2 * h);
      J[i].block(3, k, 3, 1) = rotationVector(bp[i].R * bm[i].R.transpose()) / (2 * h);
    }
  }
  const VectorXd v = s.velocity(m);
  const double H = 1e-4;  // second derivatives: truncation ~H² ≈ 1e-8, rounding ~ε/H² ≈ 1e-8
  const auto bp = bodies(m, data, advance(m, s, v, H));
  const auto bm = bodies(m, data, advance(m, s, v, -H));
  const auto bpp = bodies(m, data, advance(m, s, v, 2 * H));
  const auto bmm = bodies(m, data, advance(m, s, v, -2 * H));
  M.setZero(nv, nv);
  c.setZero(nv);
  for (std::size_t i = 0; i < nb; ++i) {
    const Eigen::Matrix3d I_W = b0[i].R * b0[i].I_body * b0[i].R.transpose();
    const Vector3d a0 = (bp[i].p - 2 * b0[i].p + bm[i].p) / (H * H);
    const Vector3d w_plus = rotationVector(bpp[i].R * b0[i].R.transpose()) / (2 * H);
    const Vector3d w_minus = rotationVector(b0[i].R * bmm[i].R.transpose()) / (2 * H);
    const Vector3d alpha0 = (w_plus - w_minus) / (2 * H);
    const Vector3d w = J[i].bottomRows(3) * v;
    MatrixXd D = MatrixXd::Zero(6, 6);
    D.topLeftCorner(3, 3) = b0[i].m * Eigen::Matrix3d::Identity();
    D.bottomRightCorner(3, 3) = I_W;
    M += J[i].transpose() * D * J[i];
    Eigen::Matrix<double, 6, 1> f;
    f << b0[i].m * a0, I_W * alpha0 + w.cross(I_W * w);
    c += J[i].transpose() * f;
  }
}

}  // namespace

TEST(ModelBuild, RejectsInvalidDescriptions) {
  auto expectThrow = [](Description d, const char* needle) {
    try {
      (void)Model::build(d);
      ADD_FAILURE() << "expected std::invalid_argument mentioning '" << needle << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  EXPECT_NO_THROW((void)Model::build(tableOne()));
  EXPECT_NO_THROW((void)Model::build(spatialArm(7)));
  {
    auto d = tableOne();
    d.links[1].axis = Vector3d(0, 1, 0);
    expectThrow(d, "link 2: a planar model needs the joint axis along");
  }
  {
    auto d = tableOne();
    d.base.com_m = Vector3d(0.01, 0, 0);
    expectThrow(d, "base.com_m must be zero");
  }
  {
    auto d = tableOne();
    d.links[2].inertia.mass_kg = 0;
    expectThrow(d, "link 3: mass must be > 0");
  }
  {
    auto d = tableOne();
    d.wheels[0].spin_inertia_kgm2 = 0;
    expectThrow(d, "wheel 1: spin inertia must be > 0");
  }
  {
    auto d = spatialArm(6);
    d.links[0].axis = Vector3d(0, 0, 2);
    expectThrow(d, "link 1: axis must be a unit vector");
  }
  {
    auto d = tableOne();
    d.links[0].joint_position_parent_m.z() = 0.1;
    expectThrow(d, "joint_position_parent_m.z = 0");
  }
  {
    auto d = tableOne();
    d.ee_rotation_last = Eigen::AngleAxisd(0.3, Vector3d::UnitX()).toRotationMatrix();
    expectThrow(d, "ee_rotation_last about z");
  }
}

TEST(ModelFromScenario, TableOneKinematicsMatchClosedForm) {
  const auto sys = tableOneSystem();
  const Model m = Model::build(describe(sys));
  EXPECT_EQ(m.nv(), 3 + 1 + 3);
  EXPECT_EQ(m.nControlled(), 4);
  EXPECT_NEAR(m.totalMass(), 19.7 + 0 + 0.23 + 0.38 + 1.15, 1e-12);
  Data d(m);
  // q = 0, θ_b = 0: the arm points along +y, the EE at r0 + Σ(r_i + l_i) with its x axis at 90°.
  const VectorXd z3 = VectorXd::Zero(3), z1 = VectorXd::Zero(1);
  forwardKinematics(m, d, State::planar(0, 0, 0, 0, 0, 0, z1, z1, z3, z3));
  EXPECT_NEAR(d.p_WE.x(), 0, 1e-15);
  EXPECT_NEAR(d.p_WE.y(), 0.16 + 0.37 + 0.286 + 0.273, 1e-14);
  EXPECT_NEAR(d.ee_angle_rad, M_PI / 2, 1e-15);
  // Random configurations against the plant test's closed form (tests/plant/plant_test.cpp).
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(m, rng);
    forwardKinematics(m, d, s);
    const double th = 2 * std::atan2(s.q_WB.z(), s.q_WB.w());
    double x = s.p_WB.x() + std::cos(th) * sys.arm.mount_m[0] - std::sin(th) * sys.arm.mount_m[1];
    double y = s.p_WB.y() + std::sin(th) * sys.arm.mount_m[0] + std::cos(th) * sys.arm.mount_m[1];
    double a = th + M_PI / 2;
    for (int i = 0; i < 3; ++i) {
      a += s.q(i);
      const auto& l = sys.arm.links[static_cast<std::size_t>(i)];
      // The link's CoM lies r_i along the link from joint i.
      EXPECT_NEAR((d.p_W_com[static_cast<std::size_t>(i)] - Vector3d(x + l.joint_to_com_m * std::cos(a),
                                                                     y + l.joint_to_com_m * std::sin(a), 0))
                      .norm(),
                  0, 1e-14);
      x += (l.joint_to_com_m + l.com_to_next_m) * std::cos(a);
      y += (l.joint_to_com_m + l.com_to_next_m) * std::sin(a);
    }
    // Both are double evaluations of the same chain of ~1 m: agreement to a few ulps of 1 m.
    EXPECT_NEAR(d.p_WE.x(), x, 1e-14);
    EXPECT_NEAR(d.p_WE.y(), y, 1e-14);
    EXPECT_NEAR(d.p_WE.z(), 0, 0);
    EXPECT_NEAR(std::remainder(d.ee_angle_rad - a, 2 * M_PI), 0, 1e-14);
  }
}

TEST(ModelFromScenario, RejectsUnknownDimensionsAndSpatialSystemsWithoutLinks) {
  auto sys = tableOneSystem();
  sys.dimension = "cylindrical";
  EXPECT_THROW((void)describe(sys), std::invalid_argument);
  sys.dimension = "spatial";  // system.spatial left empty: no links
  EXPECT_THROW((void)Model::build(describe(sys)), std::invalid_argument);
}

TEST(ModelDynamics, MassMatrixSymmetricPositiveDefiniteAndMatchesKineticEnergy) {
  for (const auto& c : allCases()) {
    SCOPED_TRACE(c.name);
    const Model m = Model::build(c.d);
    Data d(m);
    std::mt19937 rng(11);
    double worst_sym = 0, worst_energy = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const State s = randomState(m, rng);
      computeDynamics(m, d, s);
      worst_sym = std::max(worst_sym, relErr(d.M_q, d.M_q.transpose()));
      const Eigen::SelfAdjointEigenSolver<MatrixXd> es(d.M_q);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0);
      const VectorXd v = s.velocity(m);
      const double T_M = 0.5 * v.dot(d.M_q * v);
      const double T_b = kineticEnergy(m, d, s);
      worst_energy = std::max(worst_energy, std::fabs(T_M - T_b) / T_b);
    }
    EXPECT_EQ(worst_sym, 0) << "M_q is symmetrised explicitly";
    // Two sums of the same ~20 positive terms in different orders: a few ε relative.
    EXPECT_LT(worst_energy, 1e-12);
    RecordProperty(std::string("energy_rel_err_") + c.name, sci(worst_energy));
  }
}

TEST(ModelDynamics, PlanarBiasIsTheChristoffelVector) {
  // Planar coordinates (x, y, θ_b, q_rw, q) are true coordinates with v_q their derivatives, so
  // c = Ṁ v − ½ ∂(vᵀ M v)/∂q, with ∂M/∂q_k by central differences (step 1e-5: truncation ~1e-10 · |M'''|,
  // rounding ~ε|M|/h ≈ 1e-11; 1e-8 relative to |c| is well above both, and far below any missing term).
  const Model m = Model::build(tableOne());
  Data d(m);
  std::mt19937 rng(5);
  const int nv = m.nv();
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(m, rng);
    const VectorXd v = s.velocity(m);
    std::vector<MatrixXd> dM(static_cast<std::size_t>(nv));
    const double h = 1e-5;
    for (int k = 0; k < nv; ++k) {
      VectorXd e = VectorXd::Zero(nv);
      e(k) = 1;
      computeDynamics(m, d, advance(m, s, e, h));
      const MatrixXd Mp = d.M_q;
      computeDynamics(m, d, advance(m, s, e, -h));
      dM[static_cast<std::size_t>(k)] = (Mp - d.M_q) / (2 * h);
    }
    VectorXd c_fd = VectorXd::Zero(nv);
    for (int k = 0; k < nv; ++k) c_fd += dM[static_cast<std::size_t>(k)] * v * v(k);
    for (int i = 0; i < nv; ++i) c_fd(i) -= 0.5 * v.dot(dM[static_cast<std::size_t>(i)] * v);
    computeDynamics(m, d, s);
    worst = std::max(worst, relErr(d.c_q, c_fd));
  }
  EXPECT_LT(worst, 1e-8);
  RecordProperty("christoffel_rel_err", sci(worst));
}

TEST(ModelDynamics, MassAndBiasMatchVirtualPowerFromKinematics) {
  // Truth from forward kinematics alone (fdMassAndBias); its error is set by the second differences,
  // ~1e-8 relative, so 1e-6 (M: first differences only, 1e-8).
  for (const auto& c : allCases()) {
    SCOPED_TRACE(c.name);
    const Model m = Model::build(c.d);
    Data d(m);
    std::mt19937 rng(17);
    double worst_M = 0, worst_c = 0;
    for (int trial = 0; trial < 5; ++trial) {
      const State s = randomState(m, rng);
      MatrixXd M_fd;
      VectorXd c_fd;
      fdMassAndBias(m, s, M_fd, c_fd);
      computeDynamics(m, d, s);
      worst_M = std::max(worst_M, relErr(d.M_q, M_fd));
      worst_c = std::max(worst_c, relErr(d.c_q, c_fd));
    }
    EXPECT_LT(worst_M, 1e-8);
    EXPECT_LT(worst_c, 1e-6);
    RecordProperty(std::string("M_fd_rel_err_") + c.name, sci(worst_M));
    RecordProperty(std::string("c_fd_rel_err_") + c.name, sci(worst_c));
  }
}

TEST(ModelKinematics, EndEffectorJacobianAndItsRateMatchFiniteDifferences) {
  for (const auto& c : allCases()) {
    SCOPED_TRACE(c.name);
    const Model m = Model::build(c.d);
    Data d(m);
    std::mt19937 rng(23);
    const int nv = m.nv(), nt = m.nTask();
    const bool planar = m.dimension() == Dimension::Planar;
    double worst_J = 0, worst_Jd = 0;
    for (int trial = 0; trial < 10; ++trial) {
      const State s = randomState(m, rng);
      computeDynamics(m, d, s);
      const MatrixXd J = d.J_e;
      const VectorXd Jdv = d.Jdot_e_v;
      // J_e column k: EE twist along the unit velocity e_k, from poses at ±h (h = 1e-6: error ~1e-10).
      MatrixXd J_fd(nt, nv);
      const double h = 1e-6;
      for (int k = 0; k < nv; ++k) {
        VectorXd e = VectorXd::Zero(nv);
        e(k) = 1;
        forwardKinematics(m, d, advance(m, s, e, h));
        const Eigen::Isometry3d Tp = d.T_WE;
        const double ap = d.ee_angle_rad;
        forwardKinematics(m, d, advance(m, s, e, -h));
        const Vector3d lin = (Tp.translation() - d.T_WE.translation()) / (2 * h);
        const Vector3d ang = rotationVector(Tp.linear() * d.T_WE.linear().transpose()) / (2 * h);
        if (planar) {
          J_fd.col(k) << lin.x(), lin.y(), std::remainder(ap - d.ee_angle_rad, 2 * M_PI) / (2 * h);
        } else {
          J_fd.col(k) << lin, ang;
        }
      }
      worst_J = std::max(worst_J, relErr(J, J_fd));
      // J̇_e v = d/dt (J_e v) along the motion with v̇ = 0 (H = 1e-5: truncation ~1e-10, rounding ~1e-11).
      const VectorXd v = s.velocity(m);
      const double H = 1e-5;
      computeDynamics(m, d, advance(m, s, v, H));
      const VectorXd tp = d.J_e * v;
      computeDynamics(m, d, advance(m, s, v, -H));
      const VectorXd Jdv_fd = (tp - d.J_e * v) / (2 * H);
      worst_Jd = std::max(worst_Jd, relErr(Jdv, Jdv_fd));
    }
    EXPECT_LT(worst_J, 1e-8);
    EXPECT_LT(worst_Jd, 1e-7);
    RecordProperty(std::string("Je_fd_rel_err_") + c.name, sci(worst_J));
    RecordProperty(std::string("Jdv_fd_rel_err_") + c.name, sci(worst_Jd));
  }
}

TEST(ModelDynamics, MomentumIsTheBaseRowsOfTheGeneralizedMomentum) {
  // v_b is the base CoM velocity and ω_b the base angular velocity in W, so the base rows of M_q v_q are the
  // total linear momentum and the angular momentum about the base CoM: L_O = (M v)_ω + p_B × P (exact).
  for (const auto& c : allCases()) {
    SCOPED_TRACE(c.name);
    const Model m = Model::build(c.d);
    Data d(m);
    std::mt19937 rng(29);
    for (int trial = 0; trial < 20; ++trial) {
      const State s = randomState(m, rng);
      computeDynamics(m, d, s);
      const VectorXd p = d.M_q * s.velocity(m);
      const Momentum h = momentum(m, d, s);
      Vector3d P, L_B;
      if (m.dimension() == Dimension::Planar) {
        P << p(0), p(1), 0;
        L_B << 0, 0, p(2);
      } else {
        P = p.head<3>();
        L_B = p.segment<3>(3);
      }
      const Vector3d L_O = L_B + s.p_WB.cross(P);
      const double scale_P = m.totalMass() * 1.0, scale_L = scale_P * 2.0 + 10.0;
      // Rounding only: 1e-13 of the momentum scale.
      EXPECT_LT((h.linear_Ns - P).norm(), 1e-13 * scale_P);
      EXPECT_LT((h.angular_Nms - L_O).norm(), 1e-13 * scale_L);
    }
  }
}

TEST(ModelDynamics, PlanarAndSpatialCodePathsAgreeInThePlane) {
  Description ds = tableOne();
  ds.dimension = Dimension::Spatial;
  const Model mp = Model::build(tableOne()), ms = Model::build(ds);
  Data dp(mp), dsd(ms);
  const std::vector<int> idx = {0, 1, 5, 6, 7, 8, 9};
  const std::vector<int> task = {0, 1, 5};
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(mp, rng);  // planar state, also a valid spatial one
    computeDynamics(mp, dp, s);
    computeDynamics(ms, dsd, s);
    for (int a = 0; a < 7; ++a) {
      EXPECT_NEAR(dp.c_q(a), dsd.c_q(idx[a]), 1e-15 * (1 + std::fabs(dp.c_q(a))));
      for (int b = 0; b < 7; ++b) EXPECT_EQ(dp.M_q(a, b), dsd.M_q(idx[a], idx[b]));
      for (int r = 0; r < 3; ++r) EXPECT_EQ(dp.J_e(r, a), dsd.J_e(task[r], idx[a]));
    }
    for (int r = 0; r < 3; ++r) EXPECT_EQ(dp.Jdot_e_v(r), dsd.Jdot_e_v(task[r]));
    // Out-of-plane bias terms vanish for planar motion of a system symmetric about its plane.
    for (int k : {2, 3, 4}) EXPECT_NEAR(dsd.c_q(k), 0, 1e-15);
  }
}
