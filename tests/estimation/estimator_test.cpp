// The Estimator driven by readings of a known trajectory of the controller's own model (tests/estimation/
// estimation_fixtures.hpp): the model is exact, so what is left is the 1 ms step (the prediction holds the
// acceleration of the interval's start, the joint rates use the Jacobian of the previous tick) and the noise.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <cstring>
#include <random>

#include "ccsim/estimation/estimator.hpp"
#include "estimation_fixtures.hpp"

using namespace ccsim;
using estimation::test::ModelTruth;
using estimation::test::SteadyAxis;
using estimation::test::Tick;
using estimation::test::paperScenario;
using estimation::test::steadyAxis;

namespace {

constexpr int kTicks = 3000;  // 3 s at 1 kHz
constexpr int kSettle = 500;  // errors are judged from 0.5 s on (the gains have reached their steady values)

const scenario::Scenario& fig5a() {
  static const scenario::Scenario s = paperScenario("fig5a_ccc_ideal.yaml");
  return s;
}
const scenario::Scenario& fig5b() {
  static const scenario::Scenario s = paperScenario("fig5b_ccc_nonideal.yaml");
  return s;
}
// Each CTest entry runs its test alone: the truth of a scenario is made once per process, when first asked for.
const std::vector<Tick>& truthOf(const scenario::Scenario& s) {
  if (&s == &fig5a()) {
    static const std::vector<Tick> a = ModelTruth(fig5a(), true).run(kTicks);
    return a;
  }
  static const std::vector<Tick> b = ModelTruth(fig5b(), true).run(kTicks);
  return b;
}

std::vector<ports::SensorReadings> exactReadings(const std::vector<Tick>& truth) {
  std::vector<ports::SensorReadings> r;
  for (const Tick& t : truth) r.push_back(t.exact);
  return r;
}

// White noise of the scenario's σ on what the cameras measure: base, EE and target positions, EE and target angles.
std::vector<ports::SensorReadings> noisyCameras(const scenario::Scenario& s, const std::vector<Tick>& truth,
                                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sp = s.sensors.camera_position_sigma_m, sa = s.sensors.camera_angle_sigma_rad;
  std::vector<ports::SensorReadings> r = exactReadings(truth);
  for (auto& x : r) {
    for (auto* v : {&x.base_position_m, &x.ee_position_m, &x.target_position_m})
      for (double& c : *v) c += sp * n01(rng);
    x.ee_angle_rad += sa * n01(rng);
    x.target_angle_rad += sa * n01(rng);
  }
  return r;
}

std::vector<ports::SensorReadings> runEstimator(const scenario::Scenario& s, const std::vector<Tick>& truth,
                                                const std::vector<ports::SensorReadings>& in) {
  estimation::Estimator est(s);
  const long sc_every = std::lround(s.controller.manipulator_rate_hz / s.controller.spacecraft_rate_hz);
  std::vector<ports::SensorReadings> out(in.size());
  for (std::size_t k = 0; k < in.size(); ++k)
    est.update(in[k], truth[k].applied, static_cast<long>(k) % sc_every == 0, out[k]);
  return out;
}

Eigen::VectorXd estimatedVq(const ports::SensorReadings& o) {
  const Eigen::Index nw = static_cast<Eigen::Index>(o.wheel_rate_radps.size());
  const Eigen::Index nj = static_cast<Eigen::Index>(o.joint_rate_radps.size());
  Eigen::VectorXd v(3 + nw + nj);
  v(0) = o.base_velocity_mps[0], v(1) = o.base_velocity_mps[1], v(2) = o.base_rate_radps;
  for (Eigen::Index w = 0; w < nw; ++w) v(3 + w) = o.wheel_rate_radps[static_cast<std::size_t>(w)];
  for (Eigen::Index j = 0; j < nj; ++j) v(3 + nw + j) = o.joint_rate_radps[static_cast<std::size_t>(j)];
  return v;
}

// M = J_arm⁻¹ [I₃ | −J_b | −J_w] at J: the joint rates' sensitivity to the errors of [v_e, v_b θ̇_b, q̇_rw].
Eigen::MatrixXd jointRateSensitivity(const Eigen::MatrixXd& J, int nw, int nj) {
  const Eigen::MatrixXd Jarm_inv = J.rightCols(nj).inverse();
  Eigen::MatrixXd S(3, 3 + 3 + nw);
  S << Eigen::Matrix3d::Identity(), -J.leftCols(3 + nw);
  return Jarm_inv * S;
}

double maxAbs(const std::vector<Tick>& truth, const std::function<double(const Tick&)>& f) {
  double m = 0;
  for (const Tick& t : truth) m = std::max(m, std::abs(f(t)));
  return m;
}

}  // namespace

// (a) Exact readings, exact model. The only error source left is the 1 ms step: over [t_{k-1}, t_k] the filters
// predict with the acceleration at t_{k-1} while the truth's changes (the state moves under the held torque), an
// unmodelled acceleration b_k = Δv/T − a(t_{k-1}+) that the test takes from the truth itself (~ȧ T/2). Each axis's
// steady filter (computed independently: steadyAxis; ideal sensors give every filter the same tiny variance, so
// with q ∝ r only the bandwidths matter and r = 1 is used) turns it into errors |e| ≤ ‖h‖₁ max|b|. The bound is
// 1.5 × that: the 0.5 covers the gains' approach to steady state, the coupling of the estimate's own error into
// the model's prediction (∂a/∂v̂ ~ |q̇| ≪ ω) and b's T² terms. The RK4 truth (10 substeps a tick) is exact to
// ~1e-15, inside the 1e-12 floor kept for round-off. The joint rates add the second 1 ms effect, the Jacobian of
// the previous tick: q̇_lag = J_arm(t_{k-1})⁻¹ (v_e − J_b v_b − J_w q̇_rw)(t_k) is what perfect filters would give;
// the bound is |q̇_lag − q̇| plus the filters' bounds through J_arm⁻¹ [I | −J_b | −J_w].
TEST(Estimator, ExactReadingsTrackTheTruthWithinTheOneMillisecondStepBound) {
  const scenario::Scenario& s = fig5a();
  ASSERT_FALSE(s.sensors.noise);
  ASSERT_EQ(s.controller.spacecraft_rate_hz, s.controller.manipulator_rate_hz);
  const std::vector<Tick>& truth = truthOf(s);
  const std::vector<ports::SensorReadings> out = runEstimator(s, truth, exactReadings(truth));
  const int nw = static_cast<int>(truth[0].exact.wheel_rate_radps.size());
  const int nj = static_cast<int>(truth[0].exact.joint_rate_radps.size());
  const double T = 1.0 / s.controller.manipulator_rate_hz;
  const auto& e = s.controller.estimator;
  auto w4 = [](double w) { return w * w * w * w; };
  const SteadyAxis base_xy = steadyAxis(T, w4(e.base_bandwidth_radps) * T, 0, {0}, {1});
  const SteadyAxis base_th = steadyAxis(T, w4(e.base_bandwidth_radps) * T, 0, {0, 1}, {1, 1});
  const SteadyAxis ee = steadyAxis(T, w4(e.ee_bandwidth_radps) * T,
                                   std::pow(e.bias_bandwidth_radps, 6) * T, {0}, {1});
  const SteadyAxis target = steadyAxis(T, w4(e.target_bandwidth_radps) * T, 0, {0}, {1});
  const SteadyAxis wheel = steadyAxis(T, e.wheel_bandwidth_radps * e.wheel_bandwidth_radps * T, 0, {1}, {1});
  const double margin = 1.5, floor = 1e-12;

  std::vector<double> bq(static_cast<std::size_t>(3 + nw + nj));
  for (std::size_t i = 0; i < bq.size(); ++i)
    bq[i] = maxAbs(truth, [i](const Tick& t) { return t.b_q(static_cast<Eigen::Index>(i)); });
  Eigen::Vector3d be, bt;
  for (int i = 0; i < 3; ++i) {
    be(i) = maxAbs(truth, [i](const Tick& t) { return t.b_e(i); });
    bt(i) = maxAbs(truth, [i](const Tick& t) { return t.b_t(i); });
  }
  // Velocity-error bounds of [v_e (3), v_b, θ̇_b, q̇_rw (nw)], the order of jointRateSensitivity.
  Eigen::VectorXd vbound(6 + nw);
  for (int i = 0; i < 3; ++i) vbound(i) = margin * ee.l1_v * be(i);
  vbound(3) = margin * base_xy.l1_v * bq[0];
  vbound(4) = margin * base_xy.l1_v * bq[1];
  vbound(5) = margin * base_th.l1_v * bq[2];
  for (int w = 0; w < nw; ++w) vbound(6 + w) = margin * wheel.l1_v * bq[static_cast<std::size_t>(3 + w)];

  struct Worst {
    double err = 0, ratio = 0;
    void see(double error, double bound) {
      err = std::max(err, error);
      ratio = std::max(ratio, error / bound);
    }
  } base_p, base_v, base_a, base_r, wheel_r, ee_p, ee_a, ee_v, tgt_p, tgt_v, tgt_a, tgt_r, qd;
  double worst_lag = 0, worst_qd_rel = 0, max_qd = 0, worst_qd_now = 0;
  for (int k = kSettle; k < kTicks; ++k) {
    const Tick& t = truth[static_cast<std::size_t>(k)];
    const Tick& tp = truth[static_cast<std::size_t>(k - 1)];
    const ports::SensorReadings& o = out[static_cast<std::size_t>(k)];
    const ports::SensorReadings& x = t.exact;
    for (int i = 0; i < 2; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      base_p.see(std::abs(o.base_position_m[ui] - x.base_position_m[ui]), margin * base_xy.l1_p * bq[ui] + floor);
      base_v.see(std::abs(o.base_velocity_mps[ui] - x.base_velocity_mps[ui]), vbound(3 + i) + floor);
      ee_p.see(std::abs(o.ee_position_m[ui] - x.ee_position_m[ui]), margin * ee.l1_p * be(i) + floor);
      tgt_p.see(std::abs(o.target_position_m[ui] - x.target_position_m[ui]), margin * target.l1_p * bt(i) + floor);
      tgt_v.see(std::abs(o.target_velocity_mps[ui] - x.target_velocity_mps[ui]),
                margin * target.l1_v * bt(i) + floor);
    }
    base_a.see(std::abs(o.base_angle_rad - x.base_angle_rad), margin * base_th.l1_p * bq[2] + floor);
    base_r.see(std::abs(o.base_rate_radps - x.base_rate_radps), vbound(5) + floor);
    for (int w = 0; w < nw; ++w) {
      const auto uw = static_cast<std::size_t>(w);
      wheel_r.see(std::abs(o.wheel_rate_radps[uw] - x.wheel_rate_radps[uw]), vbound(6 + w) + floor);
    }
    ee_a.see(std::abs(o.ee_angle_rad - x.ee_angle_rad), margin * ee.l1_p * be(2) + floor);
    tgt_a.see(std::abs(o.target_angle_rad - x.target_angle_rad), margin * target.l1_p * bt(2) + floor);
    tgt_r.see(std::abs(o.target_rate_radps - x.target_rate_radps), margin * target.l1_v * bt(2) + floor);
    // The EE twist the estimate implies: the EE filters' velocities, recovered through the Jacobian the joint rates
    // were solved with, to be compared with the true twist now. The estimator uses the previous tick's; through
    // this tick's as well (the smaller error counts), so that removing the 1 ms lag would not fail this check.
    const Eigen::Vector3d v_e_hat = tp.J_e * estimatedVq(o), v_e_hat_now = t.J_e * estimatedVq(o);
    for (int i = 0; i < 3; ++i)
      ee_v.see(std::min(std::abs(v_e_hat(i) - t.v_e(i)), std::abs(v_e_hat_now(i) - t.v_e(i))), vbound(i) + floor);
    // Joint rates.
    const Eigen::MatrixXd M = jointRateSensitivity(tp.J_e, nw, nj);
    Eigen::VectorXd rhs = t.v_e - tp.J_e.leftCols(3 + nw) * t.v_q.head(3 + nw);
    const Eigen::VectorXd qd_lag = tp.J_e.rightCols(nj).partialPivLu().solve(rhs);
    const Eigen::VectorXd filt = M.cwiseAbs() * vbound;
    // Diagnostic only: the joint rates the same filtered velocities give through the Jacobian of this tick.
    const Eigen::VectorXd vq_hat = estimatedVq(o);
    const Eigen::VectorXd qd_now = t.J_e.rightCols(nj).partialPivLu().solve(
        Eigen::VectorXd(v_e_hat - t.J_e.leftCols(3 + nw) * vq_hat.head(3 + nw)));
    for (int j = 0; j < nj; ++j) worst_qd_now = std::max(worst_qd_now, std::abs(qd_now(j) - t.v_q(3 + nw + j)));
    for (int j = 0; j < nj; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double true_qd = t.v_q(3 + nw + j);
      const double lag = std::abs(qd_lag(j) - true_qd);
      worst_lag = std::max(worst_lag, lag);
      max_qd = std::max(max_qd, std::abs(true_qd));
      const double err = std::abs(o.joint_rate_radps[uj] - true_qd);
      qd.see(err, lag + filt(j) + floor);
      worst_qd_rel = std::max(worst_qd_rel, err);
    }
  }
  std::printf("max|b|: base %.3g %.3g %.3g, ee %.3g %.3g %.3g, target %.3g %.3g %.3g\n", bq[0], bq[1], bq[2],
              be(0), be(1), be(2), bt(0), bt(1), bt(2));
  std::printf("l1: base_xy p %.3g v %.3g; base_th p %.3g v %.3g; ee p %.3g v %.3g; target p %.3g v %.3g; wheel v %.3g\n",
              base_xy.l1_p, base_xy.l1_v, base_th.l1_p, base_th.l1_v, ee.l1_p, ee.l1_v, target.l1_p, target.l1_v,
              wheel.l1_v);
  auto show = [](const char* n, const Worst& w) { std::printf("  %-14s max err %.3e  max err/bound %.3f\n", n, w.err, w.ratio); };
  show("base pos", base_p), show("base vel", base_v), show("base angle", base_a), show("base rate", base_r);
  show("wheel rate", wheel_r), show("ee pos", ee_p), show("ee angle", ee_a), show("ee twist", ee_v);
  show("target pos", tgt_p), show("target vel", tgt_v), show("target angle", tgt_a), show("target rate", tgt_r);
  show("joint rates", qd);
  std::printf("  joint rates: max |q̇| %.3e, max Jacobian-lag error %.3e, max error %.3e (%.3e through this tick's J)\n",
              max_qd, worst_lag, worst_qd_rel, worst_qd_now);
  for (const auto* w : {&base_p, &base_v, &base_a, &base_r, &wheel_r, &ee_p, &ee_a, &ee_v, &tgt_p, &tgt_v, &tgt_a,
                        &tgt_r, &qd})
    EXPECT_LE(w->ratio, 1.0);
}

// (b) Camera noise of the scenario's σ (fig5b: noise on, the estimator's variances are the sensors'). The joint
// rates' rms error (from 0.5 s on) is asserted twice: (1) against what the filters promise: the noise-driven part is
// at most the steady P_vv of each filter (P includes the fictitious process noise q the exact truth lacks, so the
// actual error covariance, the same Lyapunov recursion without q, lies below it), mapped through
// J_arm⁻¹ [I | −J_b] with the filters independent; rms(total) ≤ rms(deterministic) + rms(noise), the deterministic
// part measured by the same estimator on the exact readings, and 1.5 × on the noise part for the sampling spread
// of an rms over ~25 correlation times (3.5 s.d.); (2) against eq. 77's first-difference noise of the encoders,
// σ = √(2/ΔT² · q²/12), which the estimate replaces: rms < 0.1 σ ("well below"; the a-priori estimate with
// ω_e = 10 rad/s is ~0.01–0.02).
TEST(Estimator, NoisyCamerasGiveJointRatesWellBelowTheFirstDifferenceNoise) {
  const scenario::Scenario& s = fig5b();
  ASSERT_TRUE(s.sensors.noise);
  const std::vector<Tick>& truth = truthOf(s);
  const std::vector<ports::SensorReadings> noisy = runEstimator(s, truth, noisyCameras(s, truth, 77));
  const std::vector<ports::SensorReadings> exact = runEstimator(s, truth, exactReadings(truth));
  const int nw = static_cast<int>(truth[0].exact.wheel_rate_radps.size());
  const int nj = static_cast<int>(truth[0].exact.joint_rate_radps.size());
  const double T = 1.0 / s.controller.manipulator_rate_hz;
  const auto& e = s.controller.estimator;
  const double rp = std::pow(s.sensors.camera_position_sigma_m, 2), ra = std::pow(s.sensors.camera_angle_sigma_rad, 2);
  auto w4 = [](double w) { return w * w * w * w; };
  const double wd6 = std::pow(e.bias_bandwidth_radps, 6);
  const SteadyAxis ee_xy = steadyAxis(T, w4(e.ee_bandwidth_radps) * rp * T, wd6 * rp * T, {0}, {rp});
  const SteadyAxis ee_th = steadyAxis(T, w4(e.ee_bandwidth_radps) * ra * T, wd6 * ra * T, {0}, {ra});
  const SteadyAxis base_xy = steadyAxis(T, w4(e.base_bandwidth_radps) * rp * T, 0, {0}, {rp});
  // Variances of [v_e x, y, θ, v_b x, y, θ̇_b, q̇_rw]: attitude, gyro and wheels are fed exact here.
  Eigen::VectorXd pvv = Eigen::VectorXd::Zero(6 + nw);
  pvv << ee_xy.P(1, 1), ee_xy.P(1, 1), ee_th.P(1, 1), base_xy.P(1, 1), base_xy.P(1, 1), Eigen::VectorXd::Zero(1 + nw);

  const double dT = s.sensors.velocity_difference_period_s, qres = s.sensors.encoder_resolution_rad;
  const double sigma77 = std::sqrt(2.0 / (dT * dT) * qres * qres / 12.0);
  Eigen::VectorXd sum_n = Eigen::VectorXd::Zero(nj), sum_x = Eigen::VectorXd::Zero(nj), sum_p = Eigen::VectorXd::Zero(nj);
  int n = 0;
  for (int k = kSettle; k < kTicks; ++k, ++n) {
    const Tick& t = truth[static_cast<std::size_t>(k)];
    const Eigen::MatrixXd M = jointRateSensitivity(truth[static_cast<std::size_t>(k - 1)].J_e, nw, nj);
    sum_p += M.cwiseAbs2() * pvv;
    for (int j = 0; j < nj; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double true_qd = t.v_q(3 + nw + j);
      sum_n(j) += std::pow(noisy[static_cast<std::size_t>(k)].joint_rate_radps[uj] - true_qd, 2);
      sum_x(j) += std::pow(exact[static_cast<std::size_t>(k)].joint_rate_radps[uj] - true_qd, 2);
    }
  }
  for (int j = 0; j < nj; ++j) {
    const double rms_n = std::sqrt(sum_n(j) / n), rms_x = std::sqrt(sum_x(j) / n), pred = std::sqrt(sum_p(j) / n);
    std::printf("joint %d: rms error noisy %.3e (exact readings %.3e), P-bound %.3e, eq. 77 sigma %.3e: ratio %.4f\n",
                j + 1, rms_n, rms_x, pred, sigma77, rms_n / sigma77);
    EXPECT_LE(rms_n, rms_x + 1.5 * pred) << "joint " << j + 1;
    EXPECT_LT(rms_n / sigma77, 0.1) << "joint " << j + 1;
  }
}

// (c) Encoders, F/T sensor and gripper switches (and the time stamp) are passed through unchanged, bit for bit,
// also when the gripper's switch reports a hold (the estimator then changes its model, not the readings).
TEST(Estimator, PassesEncodersForceAndGripperSwitchesThrough) {
  const scenario::Scenario& s = fig5a();
  const std::vector<Tick>& truth = truthOf(s);
  for (bool holding : {false, true}) {
    estimation::Estimator est(s);
    ports::SensorReadings o;
    for (std::size_t k = 0; k < 20; ++k) {
      ports::SensorReadings in = truth[k].exact;
      for (std::size_t j = 0; j < in.joint_angle_rad.size(); ++j)
        in.joint_angle_rad[j] = 0.003 * std::round(in.joint_angle_rad[j] / 0.003) + 1e-7 * static_cast<double>(k);
      in.contact_force_W_N = {0.1 + 0.01 * static_cast<double>(k), -0.37};
      in.contact_force_N = 0.4242;
      in.gripper_closure = 0.05 * static_cast<double>(k);
      in.gripper_holding = holding && k >= 10;
      in.gripper_missed = !holding;
      in.t_s = 12.5 + static_cast<double>(k);
      est.update(in, truth[k].applied, true, o);
      EXPECT_EQ(o.joint_angle_rad, in.joint_angle_rad) << "tick " << k;
      EXPECT_EQ(o.contact_force_W_N, in.contact_force_W_N) << "tick " << k;
      EXPECT_EQ(o.contact_force_N, in.contact_force_N);
      EXPECT_EQ(o.gripper_closure, in.gripper_closure);
      EXPECT_EQ(o.gripper_holding, in.gripper_holding);
      EXPECT_EQ(o.gripper_missed, in.gripper_missed);
      EXPECT_EQ(o.t_s, in.t_s);
      for (double v : o.joint_rate_radps) EXPECT_TRUE(std::isfinite(v)) << "tick " << k;
    }
  }
}

// (d) Not holding: the target's acceleration is the measured force over the believed target mass (the same
// division: equal to 4 ulp), and its angular acceleration (r_c × F)/I_t with r_c the contact point turned by the
// estimated target angle (1e-12 relative: the same expression, other operation order).
TEST(Estimator, TargetAccelerationIsTheMeasuredForceOverTheBelievedTargetMass) {
  const scenario::Scenario& s = fig5b();
  const scenario::System believed = model::believedSystem(s);
  const double m = believed.target.mass_kg, I = believed.target.inertia_kgm2;
  const double cx = believed.target.contact_point_m[0], cy = believed.target.contact_point_m[1];
  const std::vector<Tick>& truth = truthOf(s);
  const std::vector<ports::SensorReadings> out = runEstimator(s, truth, exactReadings(truth));
  for (std::size_t k = 0; k < 200; ++k) {
    const ports::SensorReadings& in = truth[k].exact;
    const ports::SensorReadings& o = out[k];
    ASSERT_GT(std::abs(in.contact_force_W_N[1]), 0.004);
    EXPECT_DOUBLE_EQ(o.target_acceleration_mps2[0], in.contact_force_W_N[0] / m);
    EXPECT_DOUBLE_EQ(o.target_acceleration_mps2[1], in.contact_force_W_N[1] / m);
    const double c = std::cos(o.target_angle_rad), sn = std::sin(o.target_angle_rad);
    const double rx = c * cx - sn * cy, ry = sn * cx + c * cy;
    const double alpha = (rx * in.contact_force_W_N[1] - ry * in.contact_force_W_N[0]) / I;
    EXPECT_NEAR(o.target_angular_acceleration_radps2, alpha, 1e-12 * std::abs(alpha) + 1e-300);
  }
}

// (e) The same inputs twice give bit-identical outputs.
TEST(Estimator, IsDeterministic) {
  const scenario::Scenario& s = fig5b();
  const std::vector<Tick>& truth = truthOf(s);
  const std::vector<ports::SensorReadings> in = noisyCameras(s, truth, 5);
  const std::vector<ports::SensorReadings> a = runEstimator(s, truth, in), b = runEstimator(s, truth, in);
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  auto same1 = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (std::size_t k = 0; k < a.size(); ++k) {
    const ports::SensorReadings &x = a[k], &y = b[k];
    const bool eq = same(x.base_position_m, y.base_position_m) && same1(x.base_angle_rad, y.base_angle_rad) &&
                    same(x.base_velocity_mps, y.base_velocity_mps) && same1(x.base_rate_radps, y.base_rate_radps) &&
                    same(x.wheel_rate_radps, y.wheel_rate_radps) && same(x.joint_angle_rad, y.joint_angle_rad) &&
                    same(x.joint_rate_radps, y.joint_rate_radps) && same(x.ee_position_m, y.ee_position_m) &&
                    same1(x.ee_angle_rad, y.ee_angle_rad) && same(x.target_position_m, y.target_position_m) &&
                    same1(x.target_angle_rad, y.target_angle_rad) &&
                    same(x.target_velocity_mps, y.target_velocity_mps) &&
                    same1(x.target_rate_radps, y.target_rate_radps) &&
                    same(x.target_acceleration_mps2, y.target_acceleration_mps2) &&
                    same1(x.target_angular_acceleration_radps2, y.target_angular_acceleration_radps2);
    ASSERT_TRUE(eq) << "tick " << k;
  }
}

// (g) controller.estimator.type: none gives no estimator; an unknown type is refused by the schema, and by
// makeEstimator itself if it gets past it.
TEST(Estimator, MakeEstimatorReturnsNullForNoneAndRejectsUnknownTypes) {
  const std::string path = std::string(CCSIM_SOURCE_DIR) + "/scenarios/paper/fig5a_ccc_ideal.yaml";
  EXPECT_EQ(estimation::makeEstimator(scenario::loadScenario(path, {{"controller.estimator.type=none"}}).scenario),
            nullptr);
  EXPECT_EQ(estimation::makeEstimator(scenario::loadScenario(path).scenario), nullptr) << "the default is none";
  EXPECT_NE(estimation::makeEstimator(fig5a()), nullptr);
  EXPECT_THROW(scenario::loadScenario(path, {{"controller.estimator.type=extended"}}), scenario::ScenarioError);
  scenario::Scenario bad = fig5a();
  bad.controller.estimator.type = "extended";
  EXPECT_THROW(estimation::makeEstimator(bad), std::invalid_argument);
}

TEST(Estimator, RejectsReadingsOfTheWrongSize) {
  estimation::Estimator est(fig5a());
  ports::SensorReadings in = truthOf(fig5a())[0].exact, o;
  in.joint_angle_rad.pop_back();
  EXPECT_THROW(est.update(in, truthOf(fig5a())[0].applied, true, o), std::invalid_argument);
}
