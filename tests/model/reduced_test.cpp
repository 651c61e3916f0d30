// The reduced Euler-angle form (eqs. 12–37) against a second route: the full model's forward dynamics mapped
// to d/dt v̄_cont with the test's own ZYX Euler-rate matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "model_fixtures.hpp"

using namespace ccsim::model;
using namespace ccsim::model::test;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

// The test's own ZYX convention: R = Rz(ψ) Ry(θ) Rx(φ), angles [φ, θ, ψ]; ω = E θ̇ built from the definition
// ω = ψ̇ e_z + θ̇ Rz(ψ) e_y + φ̇ Rz(ψ) Ry(θ) e_x.
Matrix3d rotZyx(const Vector3d& e) {
  return (Eigen::AngleAxisd(e.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(e.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

Matrix3d rateMatrix(const Vector3d& e) {
  const Matrix3d Rz = Eigen::AngleAxisd(e.z(), Vector3d::UnitZ()).toRotationMatrix();
  const Matrix3d Ry = Eigen::AngleAxisd(e.y(), Vector3d::UnitY()).toRotationMatrix();
  Matrix3d E;
  E.col(0) = Rz * Ry * Vector3d::UnitX();
  E.col(1) = Rz * Vector3d::UnitY();
  E.col(2) = Vector3d::UnitZ();
  return E;
}

// Ė along θ + t θ̇ by a fourth-order central difference (h = 1e-3: truncation ~h⁴ ≈ 1e-12, rounding ~ε/h ≈ 1e-13).
Matrix3d rateMatrixDot(const Vector3d& e, const Vector3d& ed) {
  const double h = 1e-3;
  return (-rateMatrix(e + 2 * h * ed) + 8 * rateMatrix(e + h * ed) - 8 * rateMatrix(e - h * ed) +
          rateMatrix(e - 2 * h * ed)) /
         (12 * h);
}

struct Residual {
  double rel = 0;
};

// M̄* d/dt v̄_cont + c̄* − J̄c*ᵀ Q_c − J̄e*ᵀ F_ext, relative to the largest term.
using ReduceFn = void (*)(const Model&, Data&, const State&);

double reducedResidual(const Model& m, Data& d, const State& s, std::mt19937& rng, ReduceFn reduce) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int nr = m.nWheels(), nm = m.nJoints(), nt = m.nTask(), nl = m.nLinear(), na = m.nAngular();
  VectorXd tau_rw(nr), tau(nm), F(nt);
  for (int k = 0; k < nr; ++k) tau_rw(k) = 0.1 * u(rng);
  for (int k = 0; k < nm; ++k) tau(k) = u(rng);
  for (int k = 0; k < nt; ++k) F(k) = 2 * u(rng);
  reduce(m, d, s);
  const VectorXd vd = forwardDynamics(m, d, s, tau_rw, tau, F);
  const VectorXd v = s.velocity(m);
  const VectorXd twist = d.J_e * v;
  const VectorXd twist_dot = d.J_e * vd + d.Jdot_e_v;
  VectorXd vbar_dot(m.nControlled());
  if (m.dimension() == Dimension::Planar) {
    vbar_dot << vd(2), twist_dot.head(2), twist_dot(2);
    // Planar angles are the angles themselves: θ̇_b = ω_z, θ̇_e = ω_e.
    EXPECT_NEAR(d.theta_b_dot(0), s.omega_W.z(), 1e-15);
    EXPECT_NEAR(d.theta_e_dot(0), twist(2), 1e-14);
  } else {
    const Vector3d tb = d.theta_b, te = d.theta_e, tbd = d.theta_b_dot, ted = d.theta_e_dot;
    // The model's angles reproduce the orientations, and its rates the angular velocities.
    EXPECT_LT((rotZyx(tb) - s.q_WB.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((rotZyx(te) - d.T_WE.linear()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((rateMatrix(tb) * tbd - s.omega_W).norm(), 1e-13);
    EXPECT_LT((rateMatrix(te) * ted - twist.tail(3)).norm(), 1e-13);
    // θ̈ = E⁻¹ (ω̇ − Ė θ̇).
    const Vector3d tbdd = rateMatrix(tb).inverse() * (Vector3d(vd.segment(nl, na)) - rateMatrixDot(tb, tbd) * tbd);
    const Vector3d tedd = rateMatrix(te).inverse() * (Vector3d(twist_dot.tail(3)) - rateMatrixDot(te, ted) * ted);
    vbar_dot << tbdd, twist_dot.head(3), tedd;
  }
  VectorXd Q_c(nr + nm);
  Q_c << tau_rw, tau;
  const VectorXd inertial = d.M_bar_star * vbar_dot;
  const VectorXd act = d.Jc_bar_star_T * Q_c, ext = d.Je_bar_star_T * F;
  const VectorXd res = inertial + d.c_bar_star - act - ext;
  const double scale = std::max({inertial.cwiseAbs().maxCoeff(), d.c_bar_star.cwiseAbs().maxCoeff(),
                                 act.cwiseAbs().maxCoeff(), ext.cwiseAbs().maxCoeff()});
  return res.cwiseAbs().maxCoeff() / scale;
}

}  // namespace

TEST(ModelReduced, MatchesForwardDynamicsPlanarSquareAndRedundant) {
  // Both routes are exact; the residual is rounding through LU/LLT solves of matrices with condition numbers
  // up to ~1e4 (mass ratios 100 kg / 0.2 kg), so 1e-10 relative leaves a margin of ~100 over what we see.
  struct C {
    const char* name;
    Description d;
  };
  for (const auto& c : {C{"planar Table I (square J_x)", tableOne()}, C{"spatial 6 joints (square J_x)", spatialArm(6)},
                        C{"spatial 7 joints (redundant)", spatialArm(7)}}) {
    SCOPED_TRACE(c.name);
    const Model m = Model::build(c.d);
    Data d(m);
    std::mt19937 rng(41);
    double worst = 0;
    for (int trial = 0; trial < 30; ++trial) {
      State s = randomState(m, rng);
      // Keep away from kinematic singularities, where J_x⁻¹ amplifies rounding without bound
      // (planar 3R: det ∝ sin q_2): σ_min / σ_max of the arm's EE Jacobian > 0.02.
      computeDynamics(m, d, s);
      const Eigen::JacobiSVD<MatrixXd> arm(d.J_e.rightCols(m.nJoints()));
      const auto& sv = arm.singularValues();
      if (sv(sv.size() - 1) < 0.02 * sv(0)) continue;
      if (m.dimension() == Dimension::Spatial) {
        // Keep the Euler angles away from θ = ±90° (E singular there): |θ_b|, |θ_e| < 70°.
        computeReduced(m, d, s);
        if (std::fabs(d.theta_b(1)) > 1.2 || std::fabs(d.theta_e(1)) > 1.2) continue;
      }
      const double r = std::max(reducedResidual(m, d, s, rng, &computeReduced),
                                reducedResidual(m, d, s, rng, &computeReducedViaCartesian));
      if (std::getenv("CCSIM_MODEL_VERBOSE")) {
        const Eigen::JacobiSVD<MatrixXd> svd(d.M_bar_star);
        std::printf("%s residual %.3g cond(M*) %.3g q %s\n", c.name, r,
                    svd.singularValues()(0) / svd.singularValues().tail(1)(0), ::testing::PrintToString(s.q.transpose()).c_str());
      }
      worst = std::max(worst, r);
    }
    EXPECT_LT(worst, 1e-10);
    RecordProperty(std::string("reduced_rel_residual_") + c.name, sci(worst));
  }
}

TEST(ModelReduced, EulerRatesMatchFiniteDifferencesOfTheAngles) {
  const Model m = Model::build(spatialArm(7));
  Data d(m);
  std::mt19937 rng(43);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = randomState(m, rng);
    computeReduced(m, d, s);
    if (std::fabs(d.theta_b(1)) > 1.2 || std::fabs(d.theta_e(1)) > 1.2) continue;
    const VectorXd tbd = d.theta_b_dot, ted = d.theta_e_dot;
    const VectorXd v = s.velocity(m);
    const double h = 1e-6;  // central differences: error ~1e-10
    computeReduced(m, d, advance(m, s, v, h));
    const VectorXd tbp = d.theta_b, tep = d.theta_e;
    computeReduced(m, d, advance(m, s, v, -h));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(tbd(k), std::remainder(tbp(k) - d.theta_b(k), 2 * M_PI) / (2 * h), 1e-8);
      EXPECT_NEAR(ted(k), std::remainder(tep(k) - d.theta_e(k), 2 * M_PI) / (2 * h), 1e-8);
    }
  }
}

TEST(ModelReduced, ReducedInertiaIsSymmetricPositiveDefinite) {
  for (const auto& desc : {tableOne(), spatialArm(6), spatialArm(7)}) {
    const Model m = Model::build(desc);
    Data d(m);
    std::mt19937 rng(47);
    const State s = randomState(m, rng);
    computeReduced(m, d, s);
    EXPECT_EQ(relErr(d.M_bar_star, d.M_bar_star.transpose()), 0);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(d.M_bar_star);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0);
  }
}

TEST(ModelReduced, RejectsArmsWithFewerJointsThanTaskCoordinates) {
  const Model m = Model::build(spatialArm(5));
  Data d(m);
  std::mt19937 rng(1);
  EXPECT_THROW(computeReduced(m, d, randomState(m, rng)), std::invalid_argument);
}

TEST(ModelReduced, DirectRouteEqualsThePapersCartesianRoute) {
  // Same quantities by two exact routes (direct Λ_c inverse vs J_x, M_x and the Schur complement, eqs. 13–30);
  // away from singularities they agree to rounding amplified by cond(J_x) ≲ 1e3: 1e-10 relative.
  for (const auto& desc : {tableOne(), spatialArm(6), spatialArm(7)}) {
    const Model m = Model::build(desc);
    Data a(m), b(m);
    std::mt19937 rng(61);
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const State s = randomState(m, rng);
      computeDynamics(m, a, s);
      const Eigen::JacobiSVD<MatrixXd> arm(a.J_e.rightCols(m.nJoints()));
      const auto& sv = arm.singularValues();
      if (sv(sv.size() - 1) < 0.02 * sv(0)) continue;
      computeReduced(m, a, s);
      computeReducedViaCartesian(m, b, s);
      worst = std::max({worst, relErr(a.M_bar_star, b.M_bar_star), relErr(a.c_bar_star, b.c_bar_star),
                        relErr(a.Jc_bar_star_T, b.Jc_bar_star_T), relErr(a.Je_bar_star_T, b.Je_bar_star_T)});
    }
    EXPECT_LT(worst, 1e-10) << "nv = " << m.nv();
    RecordProperty("routes_rel_diff_nv" + std::to_string(m.nv()), sci(worst));
  }
}

// The twist form (computeReducedTwist: eq. 26 in v_cont = [ω_b, v_e, ω_e], no Euler step) against the full model's
// forward dynamics mapped to d/dt v_cont = [ω̇_b, J_e v̇_q + J̇_e v_q] directly: M̄ v̇_cont + c̄ = J̄cᵀ Q_c + J̄eᵀ F_ext,
// at random states including base pitches past ±68.8° (1.2 rad, where the Euler form is refused by the previous test:
// this one has no singular pitch), to the same 1e-10 of the largest term; and E*ᵀ M̄ E* is the Euler form's M̄* (1e-10 of its norm).
TEST(ModelReduced, TheTwistFormMatchesForwardDynamicsAtAnyPitch) {
  const Model m = Model::build(spatialArm(7));
  Data d(m), e(m);
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  int steep = 0, checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const State s = randomState(m, rng);
    computeDynamics(m, d, s);
    const Eigen::JacobiSVD<MatrixXd> arm(d.J_e.rightCols(m.nJoints()));
    if (arm.singularValues().tail(1)(0) < 0.02 * arm.singularValues()(0)) continue;
    ++checked;
    const int nr = m.nWheels(), nm = m.nJoints(), nt = m.nTask();
    VectorXd tau_rw(nr), tau(nm), F(nt);
    for (int k = 0; k < nr; ++k) tau_rw(k) = 0.1 * u(rng);
    for (int k = 0; k < nm; ++k) tau(k) = u(rng);
    for (int k = 0; k < nt; ++k) F(k) = 2 * u(rng);
    computeReducedTwist(m, d, s);
    const VectorXd vd = forwardDynamics(m, d, s, tau_rw, tau, F);
    VectorXd vcont_dot(m.nControlled());
    vcont_dot << vd.segment(3, 3), d.J_e * vd + d.Jdot_e_v;
    VectorXd Q_c(nr + nm);
    Q_c << tau_rw, tau;
    const VectorXd inertial = d.M_bar_star * vcont_dot, act = d.Jc_bar_star_T * Q_c, ext = d.Je_bar_star_T * F;
    const VectorXd res = inertial + d.c_bar_star - act - ext;
    const double scale = std::max({inertial.cwiseAbs().maxCoeff(), d.c_bar_star.cwiseAbs().maxCoeff(),
                                   act.cwiseAbs().maxCoeff(), ext.cwiseAbs().maxCoeff()});
    worst = std::max(worst, res.cwiseAbs().maxCoeff() / scale);
    const Vector3d pitch_b = Vector3d(std::asin(std::clamp(-s.q_WB.toRotationMatrix()(2, 0), -1.0, 1.0)), 0, 0);
    if (std::fabs(pitch_b.x()) > 1.2) {
      ++steep;
      continue;  // the Euler form is not compared where it is near-singular
    }
    computeReduced(m, e, s);
    if (std::fabs(e.theta_e(1)) > 1.2) continue;
    MatrixXd Estar = MatrixXd::Identity(m.nControlled(), m.nControlled());
    Estar.topLeftCorner<3, 3>() = rateMatrix(e.theta_b);
    Estar.bottomRightCorner<3, 3>() = rateMatrix(e.theta_e);
    const MatrixXd M_star = Estar.transpose() * d.M_bar_star * Estar;
    EXPECT_LT((M_star - e.M_bar_star).norm(), 1e-10 * e.M_bar_star.norm());
  }
  EXPECT_GE(checked, 20);
  EXPECT_GE(steep, 1);  // some states past the Euler form's reach: the claim "at any pitch" is exercised
  EXPECT_LT(worst, 1e-10);
  std::printf("twist form: %d states, worst residual %.2e, %d past 70 deg of base pitch\n", checked, worst, steep);
  RecordProperty("twist_rel_residual", sci(worst));
  RecordProperty("states_past_70deg_pitch", std::to_string(steep));
}
