// The spatial plant's dynamics against independent truth: Bullet's mass matrix against the controller's own model
// (engine/model, built independently from the same scenario) at random states; the plant's trajectory under the same
// joint and wheel torques against the model's forward dynamics integrated by RK4; a free target's tumble, its
// intermediate-axis flip included, against the closed form of Euler's equations (Jacobi elliptic functions) and RK4.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "spatial_support.hpp"

using namespace ccsim;
using test::modelState;
using test::rotation;
using test::vec3;

namespace {

// A random state: the base anywhere and turned about any axis, every joint anywhere in (−π, π], wheels anywhere.
plant::SpatialDescription randomState(plant::SpatialDescription d, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-3, 3), unit(-1, 1);
  const Eigen::Quaterniond q(
      Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized()));
  d.initial.base_position_m = {pos(rng), pos(rng), pos(rng)};
  d.initial.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  d.initial.joint_angle_rad.clear();
  for (std::size_t i = 0; i < d.links.size(); ++i) d.initial.joint_angle_rad.push_back(angle(rng));
  d.target.reset();
  return d;
}

// The largest |M_bullet − M_model|_ij / sqrt(M_ii M_jj) over `trials` random states. The scale sqrt(M_ii M_jj)
// bounds |M_ij| for any positive definite matrix (Cauchy-Schwarz), so this is a relative error for every entry of a
// matrix whose entries span six orders of magnitude (SPART's 1.6 t base against its 2 kg wrist).
double worstMassMatrixError(const std::string& scenario_path, int trials) {
  const auto s = test::repoScenario(scenario_path);
  const model::Model m = model::Model::build(model::describe(s.system));
  model::Data data(m);
  std::mt19937 rng(7);
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const plant::SpatialPlant p(randomState(plant::describeSpatial(s), rng));
    const std::vector<double> M_bullet = p.massMatrix();
    model::computeDynamics(m, data, modelState(p.state()));
    const int n = m.nv();
    EXPECT_EQ(M_bullet.size(), static_cast<std::size_t>(n * n));
    if (M_bullet.size() != static_cast<std::size_t>(n * n)) return INFINITY;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double scale = std::sqrt(data.M_q(r, r) * data.M_q(c, c));
        worst = std::max(worst, std::fabs(M_bullet[static_cast<std::size_t>(r * n + c)] - data.M_q(r, c)) / scale);
      }
  }
  return worst;
}

}  // namespace

// 1e-9 of the scale: Bullet's M comes from inverting its M⁻¹ (13–17 columns of articulated-body responses), which
// costs a few digits of the 16 (its condition number is up to ~1e6 here); the massless wheel of Table I carries the
// plant's 1e-9 kg placeholder, 1e-9 of a 0.7 kg m² entry at most. Measured: Table I 8.6e-15, 7-joint 3.2e-14, SPART
// 1.8e-13.
TEST(SpatialDynamics, BulletsMassMatrixIsTheModelsAtRandomStates) {
  for (const char* path : {"scenarios/tests/table1_spatial.yaml", "scenarios/tests/spatial_7joint.yaml",
                           "scenarios/tests/spart_7dof.yaml"}) {
    const double worst = worstMassMatrixError(path, 20);
    EXPECT_LT(worst, 1e-9) << path;
    RecordProperty(std::string("worst_rel_") + path, std::to_string(worst));
    std::printf("%s: worst |ΔM_ij| / sqrt(M_ii M_jj) = %.2e\n", path, worst);
  }
}

namespace {

// The model's state integrated by classical RK4: ṗ = v, q̇_WB = ½ (0, ω_W) ⊗ q_WB (renormalised after each step),
// the wheel and joint angles by their rates, v̇_q from the model's forward dynamics under held torques.
struct ModelIntegrator {
  const model::Model& m;
  model::Data data{m};
  double max_joint_acceleration = 0;  // max |q̈_i| seen (rad/s²)

  struct Rate {
    Eigen::Vector3d p_dot;
    Eigen::Vector4d quat_dot;  // of q_WB's coefficients (x, y, z, w)
    Eigen::VectorXd q_rw_dot, q_dot, v_dot;
  };
  Rate rate(const model::State& x, const Eigen::VectorXd& tau_rw, const Eigen::VectorXd& tau) {
    model::computeDynamics(m, data, x);
    const Eigen::Quaterniond w(0, x.omega_W.x(), x.omega_W.y(), x.omega_W.z());
    return {x.v_WB, 0.5 * (w * x.q_WB).coeffs(), x.qd_rw, x.qd,
            model::forwardDynamics(m, data, x, tau_rw, tau, Eigen::VectorXd())};
  }
  model::State advance(const model::State& x, const Rate& k, double h) const {
    model::State y = x;
    y.p_WB += h * k.p_dot;
    y.q_WB.coeffs() += h * k.quat_dot;
    y.q_rw += h * k.q_rw_dot;
    y.q += h * k.q_dot;
    y.setVelocity(m, x.velocity(m) + h * k.v_dot);
    return y;
  }
  model::State step(const model::State& x, const Eigen::VectorXd& tau_rw, const Eigen::VectorXd& tau, double h) {
    const Rate k1 = rate(x, tau_rw, tau);
    max_joint_acceleration = std::max(max_joint_acceleration, k1.v_dot.tail(m.nJoints()).cwiseAbs().maxCoeff());
    const Rate k2 = rate(advance(x, k1, h / 2), tau_rw, tau);
    const Rate k3 = rate(advance(x, k2, h / 2), tau_rw, tau);
    const Rate k4 = rate(advance(x, k3, h), tau_rw, tau);
    const Rate mean{(k1.p_dot + 2 * k2.p_dot + 2 * k3.p_dot + k4.p_dot) / 6,
                    (k1.quat_dot + 2 * k2.quat_dot + 2 * k3.quat_dot + k4.quat_dot) / 6,
                    (k1.q_rw_dot + 2 * k2.q_rw_dot + 2 * k3.q_rw_dot + k4.q_rw_dot) / 6,
                    (k1.q_dot + 2 * k2.q_dot + 2 * k3.q_dot + k4.q_dot) / 6,
                    (k1.v_dot + 2 * k2.v_dot + 2 * k3.v_dot + k4.v_dot) / 6};
    model::State y = advance(x, mean, h);
    y.q_WB.normalize();
    return y;
  }
};

// The torques both sides get: smooth, every actuator driven, held over each plant step (the plant's zero-order hold).
using TorqueFn = void (*)(double t, Eigen::VectorXd& tau_rw, Eigen::VectorXd& tau);
void smoothTorques(double t, Eigen::VectorXd& tau_rw, Eigen::VectorXd& tau) {
  for (Eigen::Index k = 0; k < tau_rw.size(); ++k) tau_rw(k) = 0.05 * std::cos(3 * t + static_cast<double>(k));
  for (Eigen::Index i = 0; i < tau.size(); ++i) tau(i) = 0.02 * std::sin(2 * t + 0.7 * static_cast<double>(i));
}

// The largest difference over the run between the plant's and the model's joint angles (rad), base attitude (rad,
// the rotation between the two) and base position (m), each normalised to be comparable: angles in rad, the
// position in units of 1 m.
struct Difference {
  double joint_rad = 0, attitude_rad = 0, position_m = 0, wheel_rate_radps = 0;
  double joint_travel_rad = 0;        // the largest |q_i(t) − q_i(0)|: how far the arm moved
  double final_wheel_rate_radps = 0;  // the plant's wheel 1 at the end
  double max_joint_acceleration = 0;  // the model's largest |q̈_i|
};

Difference plantAgainstModel(double step_s, double duration_s, TorqueFn torques = smoothTorques) {
  const auto s = test::spatialScenario();
  plant::SpatialDescription d = test::moving(s);
  d.step_s = step_s;
  d.target.reset();
  plant::SpatialPlant p(d);
  const model::Model m = model::Model::build(model::describe(s.system));
  ModelIntegrator rk{m};
  model::State x = modelState(p.state());
  Eigen::VectorXd tau_rw(m.nWheels()), tau(m.nJoints());
  std::vector<double> w(static_cast<std::size_t>(m.nWheels())), j(static_cast<std::size_t>(m.nJoints()));
  constexpr int kSubsteps = 10;  // RK4 at a tenth of the plant's step: its error is ~1e-12 of the plant's
  Difference r;
  const Eigen::VectorXd q_start = x.q;
  const long n = std::lround(duration_s / step_s);
  for (long k = 0; k < n; ++k) {
    torques(static_cast<double>(k) * step_s, tau_rw, tau);
    Eigen::VectorXd::Map(w.data(), tau_rw.size()) = tau_rw;
    Eigen::VectorXd::Map(j.data(), tau.size()) = tau;
    p.setTorques(w, j);
    p.step();
    for (int sub = 0; sub < kSubsteps; ++sub) x = rk.step(x, tau_rw, tau, step_s / kSubsteps);
    const auto st = p.state();
    const model::State y = modelState(st);
    r.joint_rad = std::max(r.joint_rad, (y.q - x.q).cwiseAbs().maxCoeff());
    r.wheel_rate_radps = std::max(r.wheel_rate_radps, (y.qd_rw - x.qd_rw).cwiseAbs().maxCoeff());
    r.attitude_rad = std::max(r.attitude_rad, y.q_WB.angularDistance(x.q_WB));
    r.position_m = std::max(r.position_m, (y.p_WB - x.p_WB).norm());
    r.joint_travel_rad = std::max(r.joint_travel_rad, (x.q - q_start).cwiseAbs().maxCoeff());
  }
  r.max_joint_acceleration = rk.max_joint_acceleration;
  r.final_wheel_rate_radps = p.state().wheel_rate_radps[0];
  return r;
}

}  // namespace

// The plant and the model, the same torques on every wheel and joint for 2 s: Bullet integrates semi-implicitly
// (velocities first, positions with the new velocities), first order, so the plant's trajectory converges on the
// model's as O(dt): the difference halves with the step. A wrong frame, a lost body, a sign of a coupling term would
// leave a difference that does not shrink with it. Its size: a first-order method's global error on the joint angles
// is at most ~½ dt T max|q̈| (a local error of ½ dt² q̈ per step, T/dt steps, no growth over 2 s). Measured at 1 ms:
// joints 6.7e-4 rad (the arm travels up to 1.44 rad), base attitude 2.8e-6 rad, base position 4.3e-7 m, wheel rates 7.4e-7 rad/s.
TEST(SpatialDynamics, ThePlantFollowsTheModelsForwardDynamicsToFirstOrder) {
  const double T = 2.0;
  const Difference coarse = plantAgainstModel(1e-3, T), fine = plantAgainstModel(5e-4, T);
  std::printf("plant - model at 1 ms: joints %.2e rad (travel %.2f rad), attitude %.2e rad, position %.2e m, "
              "wheel rates %.2e rad/s\n",
              coarse.joint_rad, coarse.joint_travel_rad, coarse.attitude_rad, coarse.position_m,
              coarse.wheel_rate_radps);
  std::printf("             at 0.5 ms: joints %.2e rad, attitude %.2e rad, position %.2e m, wheel rates %.2e rad/s\n",
              fine.joint_rad, fine.attitude_rad, fine.position_m, fine.wheel_rate_radps);
  EXPECT_NEAR(coarse.joint_rad / fine.joint_rad, 2.0, 0.3);
  EXPECT_NEAR(coarse.attitude_rad / fine.attitude_rad, 2.0, 0.3);
  EXPECT_NEAR(coarse.position_m / fine.position_m, 2.0, 0.3);
  EXPECT_NEAR(coarse.wheel_rate_radps / fine.wheel_rate_radps, 2.0, 0.3);
  EXPECT_LT(coarse.joint_rad, 0.5 * 1e-3 * T * coarse.max_joint_acceleration) << coarse.max_joint_acceleration;
  EXPECT_GT(coarse.joint_travel_rad, 0.1);  // the arm moved: the comparison is not of two states at rest
}

namespace {

// Euler's equations of a torque-free body on its principal axes, I ω̇ = (I ω) × ω, by classical RK4.
Eigen::Vector3d eulerRate(const Eigen::Vector3d& I, const Eigen::Vector3d& w) {
  return (I.cwiseProduct(w)).cross(w).cwiseQuotient(I);
}
Eigen::Vector3d eulerRk4(const Eigen::Vector3d& I, const Eigen::Vector3d& w, double h) {
  const Eigen::Vector3d k1 = eulerRate(I, w), k2 = eulerRate(I, w + h / 2 * k1), k3 = eulerRate(I, w + h / 2 * k2),
                        k4 = eulerRate(I, w + h * k3);
  return w + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// The closed form (Landau & Lifshitz, Mechanics §37): for I1 < I2 < I3 and H² > 2 E I2 the body rates are Jacobi
// elliptic functions of τ = λ t, ω2 ∝ sn τ, with λ = sqrt((I3 − I2)(H² − 2 E I1) / (I1 I2 I3)) and modulus
// k² = (I2 − I1)(2 E I3 − H²) / ((I3 − I2)(H² − 2 E I1)); ω2 returns to its value after 4 K(k) in τ, K the complete
// elliptic integral of the first kind. The intermediate axis flips twice in that period.
double flipPeriod(const Eigen::Vector3d& I, const Eigen::Vector3d& w) {
  const double H2 = I.cwiseProduct(w).squaredNorm(), E2 = w.dot(I.cwiseProduct(w));
  const double k2 = (I(1) - I(0)) * (E2 * I(2) - H2) / ((I(2) - I(1)) * (H2 - E2 * I(0)));
  const double lambda = std::sqrt((I(2) - I(1)) * (H2 - E2 * I(0)) / (I(0) * I(1) * I(2)));
  EXPECT_GT(H2, E2 * I(1));
  EXPECT_LT(k2, 1.0);
  return 4 * std::comp_ellint_1(std::sqrt(k2)) / lambda;
}

// The times at which ω2 (the intermediate axis' rate) passes zero going down, linearly interpolated between samples.
struct Crossings {
  std::vector<double> t_s;
  double last_t = 0, last_w2 = 0;
  bool started = false;
  void add(double t, double w2) {
    if (started && last_w2 > 0 && w2 <= 0) t_s.push_back(last_t + (t - last_t) * last_w2 / (last_w2 - w2));
    last_t = t;
    last_w2 = w2;
    started = true;
  }
  double meanPeriod() const { return (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1); }
};

}  // namespace

// A target spinning at 2 rad/s close to its intermediate axis (I = 2, 3, 4 kg m²; ω = (0.1, 2, 0.2) rad/s on the
// principal axes, k² = 0.977): the tennis-racket flip. Its period has the closed form 4 K(k) / λ = 18.376 s; RK4 of
// Euler's equations at 0.1 ms (an independent integration) reproduces it to 1e-6. The plant, at the scenarios' 1 ms,
// flips with that period within 0.5 % over 4 periods (measured: 3.9e-5; its first-order integration drifts the
// energy, to which the period is sensitive near the separatrix, so the error halves with the step), and its body
// rates follow RK4's through the first flip within 1 % of |ω| (measured 9.0e-4), also halving with the step.
TEST(SpatialDynamics, AFreeTargetFlipsAboutItsIntermediateAxisWithEulersPeriod) {
  const Eigen::Vector3d I(2, 3, 4), w0(0.1, 2.0, 0.2);
  const double T_closed = flipPeriod(I, w0);
  const double duration = 4.2 * T_closed;
  // RK4 of Euler's equations.
  Crossings rk;
  {
    Eigen::Vector3d w = w0;
    const double h = 1e-4;
    for (long k = 0; k <= std::lround(duration / h); ++k, w = eulerRk4(I, w, h)) rk.add(static_cast<double>(k) * h, w(1));
  }
  ASSERT_GE(rk.t_s.size(), 4u);
  EXPECT_NEAR(rk.meanPeriod() / T_closed, 1.0, 1e-6);
  // The plant: the target far from the chaser (no contact), turned in W so that nothing lies on W's axes.
  auto flip = [&](double step_s, double* max_rate_error) {
    plant::SpatialDescription d = plant::describeSpatial(test::spatialScenario());
    d.step_s = step_s;
    plant::SpatialTargetDescription t;
    t.inertia.mass_kg = 50;
    t.inertia.inertia_kgm2 = {I(0), 0, 0, 0, I(1), 0, 0, 0, I(2)};
    t.size_m = {0.5, 0.5, 0.5};
    t.position_m = {40, 30, -20};
    const Eigen::Matrix3d R0 = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, 0.9, -0.4).normalized()).toRotationMatrix();
    const Eigen::Quaterniond q0(R0);
    t.orientation = {q0.w(), q0.x(), q0.y(), q0.z()};
    const Eigen::Vector3d w0_W = R0 * w0;
    t.angular_velocity_W_radps = {w0_W.x(), w0_W.y(), w0_W.z()};
    d.target = t;
    plant::SpatialPlant p(d);
    Crossings c;
    Eigen::Vector3d w_rk = w0;
    const int substeps = static_cast<int>(std::lround(step_s / 1e-4));
    *max_rate_error = 0;
    for (long k = 0; k <= std::lround(duration / step_s); ++k) {
      const auto st = p.state();
      const Eigen::Vector3d w_body = rotation(st.target.orientation).transpose() * vec3(st.target_angular_velocity_W_radps);
      c.add(st.t_s, w_body(1));
      if (st.t_s <= 0.6 * T_closed) *max_rate_error = std::max(*max_rate_error, (w_body - w_rk).norm() / w0.norm());
      for (int s = 0; s < substeps; ++s) w_rk = eulerRk4(I, w_rk, step_s / substeps);
      p.step();
    }
    return c;
  };
  double rate_error_coarse = 0, rate_error_fine = 0;
  const Crossings coarse = flip(1e-3, &rate_error_coarse), fine = flip(5e-4, &rate_error_fine);
  ASSERT_GE(coarse.t_s.size(), 4u);
  ASSERT_GE(fine.t_s.size(), 4u);
  const double e_coarse = coarse.meanPeriod() / T_closed - 1, e_fine = fine.meanPeriod() / T_closed - 1;
  std::printf("flip period: closed form %.6f s, RK4 %.6f s, plant at 1 ms %.6f s (%.2e), at 0.5 ms %.6f s (%.2e); "
              "body rates against RK4 through the first flip: %.2e, %.2e of |w|\n",
              T_closed, rk.meanPeriod(), coarse.meanPeriod(), e_coarse, fine.meanPeriod(), e_fine, rate_error_coarse,
              rate_error_fine);
  EXPECT_LT(std::fabs(e_coarse), 5e-3);
  EXPECT_NEAR(e_coarse / e_fine, 2.0, 0.4);
  EXPECT_LT(rate_error_coarse, 0.01);
  EXPECT_NEAR(rate_error_coarse / rate_error_fine, 2.0, 0.4);
  RecordProperty("flip_period_rel_error_dt1e-3", std::to_string(e_coarse));
}

// Wheel 1 driven by 2 N m for 6.5 s, past 600 rad/s (5700 rpm; Bullet's default m_maxCoordinateVelocity would hold it
// at 100 rad/s, its default damping would slow it), the rest of the chaser free: its rate is the model's (the
// difference, first order in the step, stays under 1e-4 of it; measured 2.7e-4 rad/s, 4e-7 of it) and nothing clips it.
TEST(SpatialDynamics, AWheelDrivenPast600RadPerSecondIsNotClamped) {
  const Difference d = plantAgainstModel(1e-3, 6.5, [](double, Eigen::VectorXd& tau_rw, Eigen::VectorXd& tau) {
    tau_rw.setZero();
    tau_rw(0) = 2.0;
    tau.setZero();
  });
  std::printf("wheel 1 at %.2f rad/s after 6.5 s; plant - model %.2e rad/s\n", d.final_wheel_rate_radps,
              d.wheel_rate_radps);
  EXPECT_GT(d.final_wheel_rate_radps, 600.0);
  EXPECT_LT(d.wheel_rate_radps, 1e-4 * d.final_wheel_rate_radps);
}
