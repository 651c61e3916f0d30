// AxisFilter against truths computed here: the 2×2 Riccati recursion in plain doubles, the α-β filter's closed-loop
// poles mapped to the s plane, the steady error of a constant unmodelled acceleration, wrapped angles, and the
// scalar random-walk rate filter's closed-form variance.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <random>

#include "ccsim/estimation/axis_filter.hpp"

using ccsim::estimation::AxisFilter;

namespace {

// The steady [p, v] Kalman filter with continuous white acceleration of density q and position measurements of
// variance r every T: the Riccati recursion (prior M, posterior P) iterated in plain doubles to its fixed point.
struct AlphaBeta {
  double p_pp = 0, p_pv = 0, p_vv = 0;  // posterior covariance
  double k_p = 0, k_v = 0;              // gains (α = k_p, β = k_v T)
};
AlphaBeta riccati2x2(double q, double r, double T) {
  double a = r, b = 0, c = r;
  AlphaBeta out;
  for (int i = 0; i < 400000; ++i) {
    const double ma = a + 2 * T * b + T * T * c + q * T * T * T / 3;
    const double mb = b + T * c + q * T * T / 2;
    const double mc = c + q * T;
    const double s = ma + r;
    out.k_p = ma / s;
    out.k_v = mb / s;
    a = ma - out.k_p * ma;
    b = mb - out.k_p * mb;
    c = mc - out.k_v * mb;
  }
  out.p_pp = a, out.p_pv = b, out.p_vv = c;
  return out;
}

// The gains the filter applies now: a copy measures a unit innovation.
Eigen::Vector3d positionGains(const AxisFilter& f, double r) {
  AxisFilter g = f;
  g.measurePosition(f.p() + 1.0, r);
  return {g.p() - f.p(), g.v() - f.v(), g.bias() - f.bias()};
}

// Runs a filter to its steady covariance (the state is irrelevant to it) and returns it just after a predict.
AxisFilter steadyPredicted(double q, double q_d, double r, double T, int steps) {
  AxisFilter f;
  f.init(0, 0, r, r, q, q_d);
  for (int i = 0; i < steps; ++i) {
    f.predict(0, T);
    f.measurePosition(0, r);
  }
  f.predict(0, T);
  return f;
}

}  // namespace

// (a) q_d = 0: the steady covariance and gains are the discrete algebraic Riccati solution. Both sides iterate to
// the same fixed point (contraction ≈ 1 − ωT/√2 per step, 400000 resp. 20/(ωT) steps: converged to round-off),
// by different arithmetic: relative 1e-9 leaves 5 orders above double round-off times the contraction's gain.
TEST(AxisFilter, SteadyCovarianceAndGainsSolveTheRiccatiEquation) {
  const double T = 1e-3, r = 1.5e-5 * 1.5e-5;  // the camera's σ at 1 kHz
  for (double omega : {3.0, 10.0, 30.0}) {
    const double q = AxisFilter::noiseForBandwidth(omega, r, T);
    const AlphaBeta ab = riccati2x2(q, r, T);
    const int steps = static_cast<int>(40 / (omega * T));
    AxisFilter f = steadyPredicted(q, 0, r, T, steps);
    const Eigen::Vector3d k = positionGains(f, r);
    EXPECT_NEAR(k(0), ab.k_p, 1e-9 * ab.k_p) << "omega " << omega;
    EXPECT_NEAR(k(1), ab.k_v, 1e-9 * ab.k_v) << "omega " << omega;
    EXPECT_EQ(k(2), 0.0) << "q_d = 0: the bias never moves";
    f.measurePosition(0, r);
    EXPECT_NEAR(f.varP(), ab.p_pp, 1e-9 * ab.p_pp) << "omega " << omega;
    EXPECT_NEAR(f.varV(), ab.p_vv, 1e-9 * ab.p_vv) << "omega " << omega;
    // The fixed point really solves the DARE: P = (I − K H)(F P Fᵀ + Q), checked on the p–v entry too.
    const double ma = ab.p_pp + 2 * T * ab.p_pv + T * T * ab.p_vv + q * T * T * T / 3;
    const double mb = ab.p_pv + T * ab.p_vv + q * T * T / 2;
    EXPECT_NEAR(ab.p_pv, mb * r / (ma + r), 1e-9 * ab.p_pv);
  }
}

// (b) q = ω⁴ r T: the steady α-β filter's closed-loop poles z (of (I − K H) F, z² − (2 − α − β) z + (1 − α) = 0)
// mapped by s = ln z / T are those of s² + 2ζω s + ω² with ζ = 1/√2 (the Kalman–Bucy double integrator with
// r_c = r T). The discrete filter approximates it to first order in ωT at worst: tolerance ωT, relative on ω_n and
// absolute on ζ; the gains against the continuous k_p = √2 ω, k_v = ω² the same.
TEST(AxisFilter, BandwidthFormGivesASecondOrderLoopOfNaturalFrequencyOmegaAndDampingOneOverRootTwo) {
  const double T = 1e-3, r = 1.0;
  for (double wT : {0.003, 0.01, 0.03, 0.1}) {
    const double omega = wT / T, q = AxisFilter::noiseForBandwidth(omega, r, T);
    const AxisFilter f = steadyPredicted(q, 0, r, T, static_cast<int>(40 / wT));
    const Eigen::Vector3d k = positionGains(f, r);
    const double alpha = k(0), beta = k(1) * T;
    const double tr = 2 - alpha - beta, det = 1 - alpha;
    const std::complex<double> z = (tr + std::sqrt(std::complex<double>(tr * tr - 4 * det))) / 2.0;
    const std::complex<double> s = std::log(z) / T;
    const double wn = std::abs(s), zeta = -s.real() / wn;
    EXPECT_NEAR(wn / omega, 1.0, wT) << "omega T " << wT;
    EXPECT_NEAR(zeta, M_SQRT1_2, wT) << "omega T " << wT;
    EXPECT_NEAR(k(0) / T / (std::sqrt(2.0) * omega), 1.0, wT) << "omega T " << wT;
    EXPECT_NEAR(k(1) / T / (omega * omega), 1.0, wT) << "omega T " << wT;
    RecordProperty("wn_rel_err_wT_" + std::to_string(wT), std::to_string(wn / omega - 1));
  }
}

// (c) A constant acceleration b the prediction does not know (a = 0 given, the truth accelerates at b).
// With the bias state (q_d = ω_d⁶ r T) the loop has an integrator: e_v → 0 and d → b. How fast: the steady
// continuous filter's poles are the left roots of Δ(s)Δ(−s) = −s⁶ − (q/r_c) s² + q_d/r_c (r_c = r T), i.e. with
// u = s²: u³ + ω⁴ u − ω_d⁶ = 0, whose small root gives a real pole at s ≈ −ω_d³/ω² (0.27 rad/s for ω = 10,
// ω_d = 3): the bias is learned with a time constant of ω²/ω_d³, not 1/ω_d. The test checks that pole (the steady
// discrete loop's spectral radius ρ from the filter's own gains, s = ln ρ / T, against the exact root within ωT)
// and runs N steps with ρ^N < 1e-9, so 1e-6 relative on d and e_v leaves a 1000× margin for non-normality.
// Without it (q_d = 0) the steady errors are those of the discrete loop, e = (I − (I−KH)F)⁻¹ (I−KH) g b with
// g = [T²/2, T]: the filter must match that to 1e-6 (the same decay argument), and it must be the continuous
// loop's e_v = √2 b/ω, e_p = b/ω² within ωT relative (first order, as in (b)).
TEST(AxisFilter, ConstantUnmodelledAccelerationIsLearnedByTheBiasState) {
  const double T = 1e-3, r = 1.5e-5 * 1.5e-5, omega = 10, omega_d = 3, b = 0.02, p0 = 0.3, v0 = -0.01;
  const double q = AxisFilter::noiseForBandwidth(omega, r, T), q_d = AxisFilter::biasNoiseForBandwidth(omega_d, r, T);
  const int N = 100000;
  auto truthP = [&](int k) { const double t = k * T; return p0 + v0 * t + 0.5 * b * t * t; };
  auto truthV = [&](int k) { return v0 + b * k * T; };

  AxisFilter f;
  f.init(p0, v0, r, r, q, q_d);
  for (int k = 1; k <= N; ++k) {
    f.predict(0, T);
    f.measurePosition(truthP(k), r);
  }
  // Spectral radius of the steady loop from the gains now.
  AxisFilter g = f;
  g.predict(0, T);
  const Eigen::Vector3d K = positionGains(g, r);
  Eigen::Matrix3d F;
  F << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  Eigen::Matrix3d I_kh = Eigen::Matrix3d::Identity();
  I_kh.col(0) -= K;
  const double rho = (I_kh * F).eigenvalues().cwiseAbs().maxCoeff();
  // The small root of u³ + ω⁴ u − ω_d⁶ = 0 by Newton from ω_d⁶/ω⁴.
  double u = std::pow(omega_d, 6) / std::pow(omega, 4);
  for (int i = 0; i < 50; ++i) u -= (u * u * u + std::pow(omega, 4) * u - std::pow(omega_d, 6)) / (3 * u * u + std::pow(omega, 4));
  const double slow_pole = -std::log(rho) / T;
  EXPECT_NEAR(slow_pole / std::sqrt(u), 1.0, omega * T) << "slowest pole " << slow_pole << " rad/s";
  ASSERT_LT(std::pow(rho, N), 1e-9) << "rho " << rho;
  EXPECT_NEAR(f.bias(), b, 1e-6 * b);
  EXPECT_NEAR(f.v(), truthV(N), 1e-6 * std::sqrt(2.0) * b / omega);
  RecordProperty("slowest_pole_radps", std::to_string(slow_pole));
  RecordProperty("bias_rel_err", std::to_string(f.bias() / b - 1));

  AxisFilter h;
  h.init(p0, v0, r, r, q, 0);
  for (int k = 1; k <= N; ++k) {
    h.predict(0, T);
    h.measurePosition(truthP(k), r);
  }
  AxisFilter hp = h;
  hp.predict(0, T);
  const Eigen::Vector3d K2 = positionGains(hp, r);
  Eigen::Matrix2d F2, U2;
  F2 << 1, T, 0, 1;
  U2 << 1 - K2(0), 0, -K2(1), 1;
  const Eigen::Vector2d e = (Eigen::Matrix2d::Identity() - U2 * F2).inverse() * (U2 * Eigen::Vector2d(T * T / 2, T) * b);
  const double e_p = truthP(N) - h.p(), e_v = truthV(N) - h.v();
  EXPECT_NEAR(e_p, e(0), 1e-6 * std::abs(e(0)));
  EXPECT_NEAR(e_v, e(1), 1e-6 * std::abs(e(1)));
  const double wT = omega * T;
  EXPECT_NEAR(e_v / (std::sqrt(2.0) * b / omega), 1.0, wT) << "e_v " << e_v;
  EXPECT_NEAR(e_p / (b / (omega * omega)), 1.0, wT) << "e_p " << e_p;
  EXPECT_EQ(h.bias(), 0.0);
}

// (d) Angles: measurements in (−π, π] that cross ±π. The innovation wraps, so the estimate moves on continuously
// (no step near 2π) and stays on the truth modulo 2π. Exact measurements and an exact model (constant rate, a = 0):
// the error is round-off (1e-9 rad allows ~1e6 ulps of π after 2000 steps). A plain filter on the same readings
// is pulled across the circle: the check is sensitive.
TEST(AxisFilter, AngleFilterTracksAcrossPlusMinusPiWithoutJump) {
  const double T = 1e-3, r = 2.1213e-4 * 2.1213e-4, omega = 10;
  const double q = AxisFilter::noiseForBandwidth(omega, r, T);
  for (double rate : {2.0, -2.0}) {
    const double theta0 = rate > 0 ? M_PI - 0.3 : -M_PI + 0.3;  // crosses ±π after 0.15 s
    AxisFilter f, plain;
    f.init(theta0, rate, r, r, q, 0, true);
    plain.init(theta0, rate, r, r, q, 0, false);
    double prev = f.p(), worst = 0, worst_step = 0, plain_worst = 0;
    for (int k = 1; k <= 2000; ++k) {
      const double truth = theta0 + rate * k * T;
      const double z = std::remainder(truth, 2 * M_PI);
      f.predict(0, T);
      f.measurePosition(z, r);
      plain.predict(0, T);
      plain.measurePosition(z, r);
      worst = std::max(worst, std::abs(std::remainder(f.p() - truth, 2 * M_PI)));
      worst_step = std::max(worst_step, std::abs(f.p() - prev));
      plain_worst = std::max(plain_worst, std::abs(std::remainder(plain.p() - truth, 2 * M_PI)));
      prev = f.p();
    }
    EXPECT_LT(worst, 1e-9) << "rate " << rate;
    EXPECT_LT(worst_step, 1.01 * std::abs(rate) * T) << "rate " << rate;  // one step's motion, no 2π
    EXPECT_NEAR(f.v(), rate, 1e-9) << "rate " << rate;
    EXPECT_GT(plain_worst, 0.1) << "an unwrapped filter should have been pulled off";
  }
}

// (e) Velocity measurements alone: the v channel is the scalar random-walk filter P⁻ = P + qT,
// P = P⁻ r/(P⁻ + r), whose fixed point is P = (−qT + √(q²T² + 4qTr))/2 (q = ω_v² r T, the wheel filter's form).
// Against a truth that random-walks with the modelled q, the actual error variance is P; against a constant rate
// (the modelled walk absent) it is K r/(2 − K), K = P/r (e_{k+1} = (1−K) e_k − K n_k). The sample variance of the
// AR(1) error (φ = 1 − K) over N samples has relative s.d. √(2(1+φ²)/((1−φ²)N)); the mean s.d.
// √(var (1+φ)/((1−φ)N)): both are asserted within 5 s.d. (seeded, fixed numbers; the bound is a statistical one).
TEST(AxisFilter, VelocityMeasurementsAloneConvergeWithTheRandomWalkVariance) {
  const double T = 1e-3, sigma = 0.01, r = sigma * sigma, omega_v = 20;
  const double q = omega_v * omega_v * r * T;
  const double P = (-q * T + std::sqrt(q * q * T * T + 4 * q * T * r)) / 2, K = P / r, phi = 1 - K;
  const int warm = 2000, N = 400000;
  for (bool walk : {true, false}) {
    std::mt19937_64 rng(walk ? 17 : 23);
    std::normal_distribution<double> n01(0.0, 1.0);
    AxisFilter f;
    f.init(0, 0, 0, 1.0, q);  // starts 1.5 off with a variance of 1
    double truth = 1.5, sum = 0, sum2 = 0;
    for (int k = 0; k < warm + N; ++k) {
      if (walk) truth += std::sqrt(q * T) * n01(rng);
      f.predict(0, T);
      f.measureVelocity(truth + sigma * n01(rng), r);
      if (k >= warm) {
        const double e = f.v() - truth;
        sum += e;
        sum2 += e * e;
      }
    }
    EXPECT_NEAR(f.varV(), P, 1e-9 * P);
    const double expected = walk ? P : K * r / (2 - K);
    const double mean = sum / N, var = sum2 / N - mean * mean;
    const double sd_var = std::sqrt(2 * (1 + phi * phi) / ((1 - phi * phi) * N));
    const double sd_mean = std::sqrt(expected * (1 + phi) / ((1 - phi) * N));
    EXPECT_NEAR(var / expected, 1.0, 5 * sd_var) << (walk ? "random walk" : "constant") << " var " << var;
    EXPECT_NEAR(mean, 0.0, 5 * sd_mean) << (walk ? "random walk" : "constant");
    RecordProperty(walk ? "walk_var_ratio" : "const_var_ratio", std::to_string(var / expected));
  }
}
