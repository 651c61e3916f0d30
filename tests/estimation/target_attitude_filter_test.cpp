// The target's attitude filter (engine/estimation/src/target_attitude_filter.cpp, a multiplicative EKF on Euler's
// equations) against a tumble integrated here independently (RK4 of Euler's equations and q̇ = ½ q ⊗ ω at 0.1 ms)
// through an intermediate-axis flip, measured with the camera's model of docs/sensors.md (the true orientation turned
// by a small body rotation of σ_θ a component, the angular velocity with eq. 77's σ_ω = √2 σ_θ / ΔT on each world axis).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "ccsim/estimation/axis_filter.hpp"
#include "ccsim/estimation/spatial_estimator.hpp"
#include "ccsim/estimation/target_attitude_filter.hpp"
#include "ccsim/scenario/load.hpp"

namespace ccsim::estimation {
namespace {

struct Tumble {
  Eigen::Matrix3d I;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // body axes

  Eigen::Vector3d tau_W = Eigen::Vector3d::Zero();  // a constant external moment (W)
  // A constant force (W) at a point fixed in the body (its axes, from the CoM): its moment turns with the body.
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero(), lever_T = Eigen::Vector3d::Zero();
  Eigen::Vector3d wdot(const Eigen::Vector3d& v, const Eigen::Quaterniond& at) const {
    const Eigen::Vector3d moment_W = tau_W + (at * lever_T).cross(force_W);
    return I.inverse() * (at.conjugate() * moment_W - v.cross(I * v));
  }
  static Eigen::Quaterniond qdot(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
    Eigen::Quaterniond d = q * Eigen::Quaterniond(0, v.x(), v.y(), v.z());
    d.coeffs() *= 0.5;
    return d;
  }
  void step(double h) {
    auto add = [](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double s) {
      return Eigen::Quaterniond(a.coeffs() + s * b.coeffs());
    };
    const Eigen::Vector3d k1w = wdot(w, q);
    const Eigen::Quaterniond k1q = qdot(q, w);
    const Eigen::Vector3d w2 = w + 0.5 * h * k1w;
    const Eigen::Quaterniond q2 = add(q, k1q, 0.5 * h);
    const Eigen::Vector3d k2w = wdot(w2, q2.normalized());
    const Eigen::Quaterniond k2q = qdot(q2, w2);
    const Eigen::Vector3d w3 = w + 0.5 * h * k2w;
    const Eigen::Quaterniond q3 = add(q, k2q, 0.5 * h);
    const Eigen::Vector3d k3w = wdot(w3, q3.normalized());
    const Eigen::Quaterniond k3q = qdot(q3, w3);
    const Eigen::Vector3d w4 = w + h * k3w;
    const Eigen::Quaterniond q4 = add(q, k3q, h);
    const Eigen::Vector3d k4w = wdot(w4, q4.normalized());
    const Eigen::Quaterniond k4q = qdot(q4, w4);
    w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    q.coeffs() += h / 6 * (k1q.coeffs() + 2 * k2q.coeffs() + 2 * k3q.coeffs() + k4q.coeffs());
    q.normalize();
  }
};

Eigen::Matrix3d inertia() {
  Eigen::Matrix3d I;  // a full tensor (kg m²), principal moments ≈ 0.31, 0.42, 0.55
  I << 0.32, 0.02, -0.01, 0.02, 0.42, 0.015, -0.01, 0.015, 0.54;
  return I;
}

struct Errors {
  double rate_rms = 0, angle_rms = 0, nees_mean = 0, raw_rate_rms = 0, raw_angle_rms = 0;
};

// 20 s at the manipulator period T = 2 ms from ω0 near the intermediate axis (it flips within the run); the errors
// after the first 2 s (the filter's transient at 10 rad/s is ~0.5 s).
// `tau_W`: a constant moment on the target (W), given to the filter as the push's (`told`) or not.
Errors run(bool noisy, unsigned seed, double T = 0.002, const Eigen::Vector3d& tau_W = Eigen::Vector3d::Zero(),
           bool told = true) {
  const double sigma_theta = 2.1213e-4, dT = 0.05;
  const double sigma_w = std::sqrt(2.0) * sigma_theta / dT;
  const double r_angle = measurementVariance(noisy, sigma_theta), r_rate = measurementVariance(noisy, sigma_w);
  Tumble truth{inertia(), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
  truth.w = Eigen::Vector3d(0.02, 0.6, 0.03);
  truth.tau_W = tau_W;
  truth.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto camera = [&](Eigen::Quaterniond& q_m, Eigen::Vector3d& w_m) {
    Eigen::Vector3d theta = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
    if (noisy) {
      theta = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * sigma_theta;
      dw = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * sigma_w;
    }
    q_m = truth.q * expRotation(theta);
    w_m = truth.q * truth.w + dw;
  };
  TargetAttitudeFilter f(inertia(), r_angle, r_rate, AxisFilter::noiseForBandwidth(10.0, r_angle, T));
  Eigen::Quaterniond q_m;
  Eigen::Vector3d w_m;
  camera(q_m, w_m);
  f.init(q_m, w_m);
  Errors e;
  long n = 0;
  const int sub = static_cast<int>(std::lround(T / 1e-4));  // truth at 0.1 ms
  const long steps = std::lround(20.0 / T);
  for (long k = 1; k <= steps; ++k) {
    for (int i = 0; i < sub; ++i) truth.step(T / sub);
    f.predict(told ? tau_W : Eigen::Vector3d::Zero(), T, true);
    camera(q_m, w_m);
    f.measure(q_m, w_m);
    if (static_cast<double>(k) * T < 2.0) continue;
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = logRotation(f.orientation().conjugate() * truth.q);  // the truth's rotation from the estimate, T
    err.tail<3>() = truth.w - f.angularVelocityT();
    e.angle_rms += err.head<3>().squaredNorm();
    e.rate_rms += err.tail<3>().squaredNorm();
    e.raw_angle_rms += logRotation(q_m.conjugate() * truth.q).squaredNorm();
    e.raw_rate_rms += (w_m - truth.q * truth.w).squaredNorm();
    if (noisy) e.nees_mean += err.dot(f.covariance().ldlt().solve(err));
    ++n;
  }
  for (double* v : {&e.rate_rms, &e.angle_rms, &e.raw_angle_rms, &e.raw_rate_rms}) *v = std::sqrt(*v / static_cast<double>(n));
  e.nees_mean /= static_cast<double>(n);
  return e;
}

// The tumble flips about the intermediate axis within the 20 s (checked here: ω_y changes sign), and the filter follows
// it: its angular-velocity error is a small fraction of the camera's (measured 0.030 of it: rms 3.1e-4 against
// 1.04e-2 rad/s; bound 0.1), its attitude error too (0.14 of the camera's 3.7e-4 rad; bound 0.3), and it is not
// overconfident: the mean NEES of the 6-D error is at most its 6 degrees of freedom (measured 3.2–3.3: the process
// noise of the 10 rad/s bandwidth is more than this exact model needs; bound 9, 6 with a margin for a mean of
// correlated samples). Three seeds.
TEST(TargetAttitudeFilter, FollowsAnIntermediateAxisFlipWithLessNoiseThanTheCamera) {
  {
    Tumble t{inertia(), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
    t.w = Eigen::Vector3d(0.02, 0.6, 0.03);
    double lowest = 1;
    for (int k = 0; k < 200000; ++k) {
      t.step(1e-4);
      lowest = std::min(lowest, t.w.y());
    }
    ASSERT_LT(lowest, -0.3) << "no flip in 20 s";
  }
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const Errors e = run(true, seed);
    std::printf("seed %u: rate %.3g of the camera's (%.3g rad/s), attitude %.3g of it (%.3g rad), NEES %.3g\n", seed,
                e.rate_rms / e.raw_rate_rms, e.raw_rate_rms, e.angle_rms / e.raw_angle_rms, e.raw_angle_rms, e.nees_mean);
    EXPECT_LT(e.rate_rms, 0.1 * e.raw_rate_rms) << e.rate_rms << " vs " << e.raw_rate_rms;
    EXPECT_LT(e.angle_rms, 0.3 * e.raw_angle_rms) << e.angle_rms << " vs " << e.raw_angle_rms;
    EXPECT_LT(e.nees_mean, 9.0);
    EXPECT_GT(e.nees_mean, 0.5);  // nor absurdly conservative
  }
}

// Exact measurements (the ideal sensors' variance, kExactVariance; the process noise scales with it, so the filter
// keeps its 10 rad/s bandwidth): what remains is the filter's lag behind its own prediction's error, the midpoint
// rule's, so it falls with the step at that rule's second order.
TEST(TargetAttitudeFilter, WithExactMeasurementsItsErrorIsItsIntegratorsAndSecondOrder) {
  const Errors coarse = run(false, 1, 0.002), fine = run(false, 1, 0.001);
  std::printf("exact measurements: attitude %.3g, %.3g rad; rate %.3g, %.3g rad/s\n", coarse.angle_rms,
              fine.angle_rms, coarse.rate_rms, fine.rate_rms);
  EXPECT_LT(coarse.angle_rms, 1e-6);
  EXPECT_NEAR(coarse.angle_rms / fine.angle_rms, 4.0, 1.0);
  EXPECT_NEAR(coarse.rate_rms / fine.rate_rms, 4.0, 1.0);
}

// Under a push's moment (0.02 N m about a skew world axis: the rate changes by ~0.05 rad/s a second, as much as a
// slow tumble's): told the moment, the filter keeps its accuracy (rate error under 0.1 of the camera's, measured
// 0.031); not told, its model is wrong by I⁻¹ τ and the rate error grows twenty-fold (measured 0.64; bound: twice the
// told one's), so the moment enters the prediction, in its frame.
TEST(TargetAttitudeFilter, APushsMomentEntersThePrediction) {
  const Eigen::Vector3d tau = 0.02 * Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
  const Errors told = run(true, 4, 0.002, tau, true), blind = run(true, 4, 0.002, tau, false);
  std::printf("push: rate %.3g of the camera's told the moment, %.3g not\n", told.rate_rms / told.raw_rate_rms,
              blind.rate_rms / blind.raw_rate_rms);
  EXPECT_LT(told.rate_rms, 0.1 * told.raw_rate_rms);
  EXPECT_GT(blind.rate_rms, 2 * told.rate_rms);
}

// The filter's Φ against its own step's finite differences (the error state perturbed by 1e-7 along each of its six
// directions, the step taken, the result's error state read off): at a tumble under a moment, Φ departs from the
// step's exact Jacobian at second order in T (the departure falls 4× when T halves; measured 4.00): its first-order
// term, F T, is exact in every block, the moment's ∂ω̇/∂δθ = I⁻¹ [τ_T]× included (without it the departure is
// first order, falling 2×), and its T² term is the usual ½ F² T² approximation.
TEST(TargetAttitudeFilter, ItsTransitionIsItsStepsJacobian) {
  const TargetAttitudeFilter f(inertia(), 1e-8, 1e-4, 1e-6);
  const Eigen::Quaterniond q = expRotation(Eigen::Vector3d(0.3, -0.5, 0.2));
  const Eigen::Vector3d w(0.2, 0.6, -0.1), tau(0.3, -0.2, 0.4);  // a large moment: its term dominates a block
  auto departure = [&](double T) {
    const TargetAttitudeFilter::Step nominal = f.step(q, w, tau, T, true);
    Eigen::Matrix<double, 6, 6> J;
    const double eps = 1e-7;
    for (int i = 0; i < 6; ++i) {
      Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
      e(i) = eps;
      const TargetAttitudeFilter::Step p = f.step(q * expRotation(e.head<3>()), w + e.tail<3>(), tau, T, true);
      e(i) = -eps;
      const TargetAttitudeFilter::Step m = f.step(q * expRotation(e.head<3>()), w + e.tail<3>(), tau, T, true);
      J.block<3, 1>(0, i) = (logRotation(nominal.q.conjugate() * p.q) - logRotation(nominal.q.conjugate() * m.q)) / (2 * eps);
      J.block<3, 1>(3, i) = (p.omega_T - m.omega_T) / (2 * eps);
    }
    return (J - nominal.Phi).norm();
  };
  const double coarse = departure(0.004), fine = departure(0.002);
  std::printf("Φ against the step's Jacobian: %.3g at 4 ms, %.3g at 2 ms (ratio %.2f)\n", coarse, fine, coarse / fine);
  EXPECT_GT(coarse / fine, 3.5);
  EXPECT_LT(coarse / fine, 4.5);
}

// Held (free = false: the target moves with the EE, no free body), the prediction keeps the rate and turns the
// attitude by it: after T the orientation is q ⊗ Exp(ω T) exactly (to round-off) whatever the moment, and ω is as it was.
TEST(TargetAttitudeFilter, HeldItPredictsAConstantRate) {
  const TargetAttitudeFilter f(inertia(), 1e-8, 1e-4, 1e-6);
  const Eigen::Quaterniond q = expRotation(Eigen::Vector3d(0.3, -0.5, 0.2));
  const Eigen::Vector3d w(0.2, 0.6, -0.1), tau(0.3, -0.2, 0.4);
  const TargetAttitudeFilter::Step held = f.step(q, w, tau, 0.01, false);
  EXPECT_EQ(held.omega_T, w);
  EXPECT_LT(held.q.angularDistance(q * expRotation(w * 0.01)), 1e-15);
  const TargetAttitudeFilter::Step free = f.step(q, w, tau, 0.01, true);
  EXPECT_GT((free.omega_T - w).norm(), 1e-3);  // free, the moment and the gyroscopic term change it
}

// A reading that is not a number (a camera dropout) leaves the estimate where the prediction put it, finite.
TEST(TargetAttitudeFilter, ANonFiniteReadingIsNotTaken) {
  TargetAttitudeFilter f(inertia(), 1e-8, 1e-4, 1e-6);
  f.init(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.1, 0.2, 0.3));
  f.predict(Eigen::Vector3d::Zero(), 0.002, true);
  const Eigen::Quaterniond q = f.orientation();
  const Eigen::Vector3d w = f.angularVelocityT();
  f.measure(Eigen::Quaterniond(NAN, 0, 0, 0), Eigen::Vector3d(0.1, 0.2, 0.3));
  f.measure(Eigen::Quaterniond::Identity(), Eigen::Vector3d(NAN, 0, 0));
  EXPECT_TRUE(f.orientation().coeffs().allFinite());
  EXPECT_TRUE(f.covariance().allFinite());
  EXPECT_EQ(f.orientation().coeffs(), q.coeffs());
  EXPECT_EQ(f.angularVelocityT(), w);
}

TEST(TargetAttitudeFilter, ExpAndLogAreInverse) {
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(1e-10, 0, 2e-10),
                                   Eigen::Vector3d(0, 3.0, 0)}) {
    EXPECT_LT((logRotation(expRotation(v)) - v).norm(), 1e-15 + 1e-15 * v.norm()) << v.transpose();
    const Eigen::Quaterniond q = expRotation(v);
    EXPECT_LT(q.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(v.norm(), v.norm() > 0 ? v.normalized() : v))),
              1e-15);
  }
}

// contact_ccc's scenario with Table III's noise, the spatial estimator, the target's tensor made full: the estimator,
// readings of the chaser at rest with a target, the commands (none), and the camera's noise figures.
struct EstimatorRig {
  scenario::Scenario s =
      scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/contact_ccc.yaml",
                             {{"conditions.ideal=false"}, {"sensors.noise=true"}, {"controller.estimator.type=kalman"},
                              {"system.spatial.target.inertia_kgm2=[0.32, 0.42, 0.54, 0.02, -0.01, 0.015]"},
                              {"conditions.uncertainty.target_mass_factor=1"}})
          .scenario;
  std::unique_ptr<SpatialEstimator> est = makeSpatialEstimator(s);
  double T = 1.0 / s.controller.manipulator_rate_hz, sigma = s.sensors.camera_angle_sigma_rad;
  double sigma_w = std::sqrt(2.0) * sigma / s.sensors.velocity_difference_period_s;
  ports::SpatialSensorReadings in, out;
  ports::ActuatorCommand none;
  EstimatorRig() {
    in.wheel_rate_radps.assign(s.system.spatial.wheels.size(), 0.0);
    in.joint_angle_rad = s.system.spatial.initial.joint_angles_rad;
    in.joint_rate_radps.assign(in.joint_angle_rad.size(), 0.0);
    in.has_target = true;
    none.wheel_torque_Nm.assign(in.wheel_rate_radps.size(), 0.0);
    none.joint_torque_Nm.assign(in.joint_angle_rad.size(), 0.0);
  }
  // The camera's reading of the tumble's attitude (noise about its axes) and of its angular velocity (W), into `in`;
  // returns that measured rate. n01: the test's own standard normal (its draws in the test's order).
  Eigen::Vector3d readTarget(const Tumble& truth, std::mt19937_64& rng, std::normal_distribution<double>& n01) {
    const Eigen::Quaterniond q_m = truth.q * expRotation(Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * sigma);
    const Eigen::Vector3d w_m = truth.q * truth.w + Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * sigma_w;
    in.target_orientation = {q_m.w(), q_m.x(), q_m.y(), q_m.z()};
    in.target_angular_velocity_W_radps = {w_m.x(), w_m.y(), w_m.z()};
    return w_m;
  }
};

// The spatial estimator's target (controller.estimator.type: kalman on contact_ccc, Table III's noise, the target's
// tensor made full): readings of the chaser at rest and of the tumble above through the camera's model; its estimate
// of the target's angular velocity (W) has a small fraction of the camera's error (the filter wired with the
// scenario's inertia in its order [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], its frames and its noise), and its orientation too.
TEST(TargetAttitudeFilter, TheSpatialEstimatorFiltersTheTargetsAttitude) {
  EstimatorRig rig;
  ASSERT_TRUE(rig.s.sensors.noise);
  const double T = rig.T;
  auto& in = rig.in;
  auto& out = rig.out;
  Tumble truth{inertia(), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())),
               Eigen::Vector3d(0.02, 0.6, 0.03)};
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  double err_w = 0, raw_w = 0, err_q = 0, raw_q = 0;
  long n = 0;
  const long steps = std::lround(10.0 / T), sub = std::lround(T / 1e-4);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0)
      for (long i = 0; i < sub; ++i) truth.step(T / static_cast<double>(sub));
    in.t_s = static_cast<double>(k) * T;
    const Eigen::Vector3d w_true = truth.q * truth.w, w_m = rig.readTarget(truth, rng, n01);
    const Eigen::Quaterniond q_m(in.target_orientation[0], in.target_orientation[1], in.target_orientation[2],
                                 in.target_orientation[3]);
    rig.est->update(in, rig.none, out);
    if (in.t_s < 2.0) continue;
    const Eigen::Quaterniond q_e(out.target_orientation[0], out.target_orientation[1], out.target_orientation[2],
                                 out.target_orientation[3]);
    const Eigen::Vector3d w_e(out.target_angular_velocity_W_radps.data());
    err_w += (w_e - w_true).squaredNorm();
    raw_w += (w_m - w_true).squaredNorm();
    err_q += std::pow(q_e.angularDistance(truth.q), 2);
    raw_q += std::pow(q_m.angularDistance(truth.q), 2);
    ++n;
  }
  std::printf("estimator: rate %.3g of the camera's, attitude %.3g of it\n", std::sqrt(err_w / raw_w),
              std::sqrt(err_q / raw_q));
  EXPECT_LT(std::sqrt(err_w / raw_w), 0.1);
  EXPECT_LT(std::sqrt(err_q / raw_q), 0.3);
}

// The spatial estimator's push moment (docs/estimation.md): the target pushed by 0.2 N at a point on its face 0.19 m
// from its CoM for 3 s, read as the wrist's F/T reads it (the force on the target, and its moment about an EE point
// 1 cm off the contact point), the CoM accelerating under it. Told the F/T's moment the estimator carries it to the
// target's CoM, M_E + (p_E − ĉ_T) × F = (r_c − c_T) × F, and its rate error stays a small fraction of the camera's
// (measured 0.023 of it, bound 0.1); with the moment's sign flipped the moment it carries is wrong and the error grows
// (measured 0.076; bound: twice the right one's).
double pushedTargetRateError(double moment_sign) {
  EstimatorRig rig;
  const scenario::Scenario& s = rig.s;
  const double T = rig.T;
  auto& in = rig.in;
  auto& out = rig.out;
  const double sigma_p = s.sensors.camera_position_sigma_m, mass = s.system.spatial.target.mass_kg;
  Tumble truth{inertia(), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())),
               Eigen::Vector3d(0.02, 0.1, 0.03)};
  truth.force_W = Eigen::Vector3d(0.1, -0.15, 0.08);
  truth.lever_T = Eigen::Vector3d(0.05, -0.03, -0.18);
  Eigen::Vector3d c(1.0, 0.5, 0.2), v = Eigen::Vector3d::Zero();
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01(0.0, 1.0);
  double err = 0, raw = 0;
  const long steps = std::lround(3.0 / T), sub = std::lround(T / 1e-4);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0)
      for (long i = 0; i < sub; ++i) {
        const double h = T / static_cast<double>(sub);
        truth.step(h);
        c += h * v + 0.5 * h * h * truth.force_W / mass;
        v += h * truth.force_W / mass;
      }
    in.t_s = static_cast<double>(k) * T;
    const Eigen::Vector3d r_c = c + truth.q * truth.lever_T;   // the contact point
    const Eigen::Vector3d p_E = r_c + Eigen::Vector3d(0.006, -0.004, 0.007);  // the EE point, 1 cm off it
    const Eigen::Vector3d moment_E = moment_sign * (r_c - p_E).cross(truth.force_W);
    for (int a = 0; a < 3; ++a) {
      in.target_position_m[static_cast<std::size_t>(a)] = c(a) + sigma_p * n01(rng);
      in.target_velocity_mps[static_cast<std::size_t>(a)] = v(a) + std::sqrt(2.0) / s.sensors.velocity_difference_period_s * sigma_p * n01(rng);
      in.ee_position_m[static_cast<std::size_t>(a)] = p_E(a);
      in.contact_force_W_N[static_cast<std::size_t>(a)] = truth.force_W(a);
      in.contact_moment_W_Nm[static_cast<std::size_t>(a)] = moment_E(a);
    }
    in.contact_force_N = truth.force_W.norm();
    const Eigen::Vector3d w_true = truth.q * truth.w, w_m = rig.readTarget(truth, rng, n01);
    rig.est->update(in, rig.none, out);
    if (in.t_s < 1.0) continue;
    err += (Eigen::Vector3d(out.target_angular_velocity_W_radps.data()) - w_true).squaredNorm();
    raw += (w_m - w_true).squaredNorm();
  }
  return std::sqrt(err / raw);
}

TEST(TargetAttitudeFilter, TheSpatialEstimatorCarriesTheWristMomentToTheTarget) {
  const double right = pushedTargetRateError(1.0), flipped = pushedTargetRateError(-1.0);
  std::printf("pushed: rate %.3g of the camera's with the F/T's moment, %.3g with it flipped\n", right, flipped);
  EXPECT_LT(right, 0.1);
  EXPECT_GT(flipped, 2 * right);
}

}  // namespace
}  // namespace ccsim::estimation
