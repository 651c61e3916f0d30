// The compliant EE–target contact against the analytic two-body spring-damper impact.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

// The target (16.7 kg) moves at v0 along −y onto the tip of the straight arm (q = 0: the arm lies on
// the line x = 0 through the base CoM). The force then passes through every joint axis and the base CoM:
// no joint torque, no base rotation, so the chaser responds as one rigid mass M_c and the relative motion
// is that of the reduced mass μ = M_c m_t / (M_c + m_t) on the k_e, b_e spring-damper.
constexpr double kV0 = 0.05, kGap = 1e-3;

scenario::Scenario impactScenario(double step_s) {
  const double tip_y = 0.16 + 0.37 + 0.286 + 0.273;
  const double target_y = tip_y + kGap + 0.379 / 2;
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml",
                                {{"simulation.step_s=" + std::to_string(step_s)},
                                 {"controller.manipulator_rate_hz=" + std::to_string(1.0 / step_s)},
                                 {"controller.spacecraft_rate_hz=" + std::to_string(1.0 / step_s)},
                                 {"system.arm.initial_angles_deg=[0, 0, 0]"},
                                 {"system.target.position_m=[0, " + std::to_string(target_y) + "]"},
                                 {"system.target.velocity_mps=[0, " + std::to_string(-kV0) + "]"}})
      .scenario;
}

struct Impact {
  double peak_N = 0, duration_s = 0, max_rel_momentum_change = 0;
};

Impact simulate(const scenario::Scenario& s) {
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  Impact out;
  double t_start = -1;
  const auto p0 = p.state().momentum_Ns;
  const double l0 = p.state().angular_momentum_z_Nms;
  const double scale = 16.7 * kV0;
  for (int k = 0; k < 2'000'000; ++k) {
    p.step();
    const auto& st = p.state();
    out.max_rel_momentum_change =
        std::max({out.max_rel_momentum_change, std::hypot(st.momentum_Ns[0] - p0[0], st.momentum_Ns[1] - p0[1]) / scale,
                  std::fabs(st.angular_momentum_z_Nms - l0) / scale});
    if (st.contact_force_N > 0 && t_start < 0) t_start = st.t_s;
    out.peak_N = std::max(out.peak_N, st.contact_force_N);
    if (t_start >= 0 && st.contact_force_N <= 0) {
      out.duration_s = st.t_s - t_start;
      break;
    }
  }
  return out;
}

// The analytic impact: δ(t) = v0/ω_d e^{−ζω0 t} sin(ω_d t), F = k δ + b δ̇, contact ends when F reaches 0.
Impact analytic(double mu) {
  const double k = 1e6, b = 100;
  const double w0 = std::sqrt(k / mu), zeta = b / (2 * std::sqrt(k * mu)), wd = w0 * std::sqrt(1 - zeta * zeta);
  Impact out;
  for (double t = 0; t < 1.0; t += 1e-8) {
    const double e = std::exp(-zeta * w0 * t);
    const double d = kV0 / wd * e * std::sin(wd * t);
    const double dd = kV0 * e * (std::cos(wd * t) - zeta * w0 / wd * std::sin(wd * t));
    const double f = k * d + b * dd;
    if (t > 0 && f <= 0) {
      out.duration_s = t;
      break;
    }
    out.peak_N = std::max(out.peak_N, f);
  }
  return out;
}

}  // namespace

TEST(Contact, ImpactMatchesTheAnalyticTwoBodySpringDamper) {
  const double m_c = 19.7 + 0.23 + 0.38 + 1.15, m_t = 16.7;
  const Impact truth = analytic(m_c * m_t / (m_c + m_t));
  const Impact sim = simulate(impactScenario(1e-4));
  ASSERT_GT(sim.duration_s, 0) << "no contact, or it never ended";
  // The contact model's acceptance: within 2 % of the analytic peak force and contact duration at the plant step.
  EXPECT_NEAR(sim.peak_N, truth.peak_N, 0.02 * truth.peak_N);
  EXPECT_NEAR(sim.duration_s, truth.duration_s, 0.02 * truth.duration_s);
  RecordProperty("peak_N", std::to_string(sim.peak_N) + " vs analytic " + std::to_string(truth.peak_N));
  RecordProperty("duration_s", std::to_string(sim.duration_s) + " vs analytic " + std::to_string(truth.duration_s));
}

TEST(Contact, ForcesAreEqualAndOppositeSoMomentumIsConservedThroughTheImpact) {
  const Impact sim = simulate(impactScenario(1e-4));
  // Equal and opposite forces through one point: what remains is Bullet's O(dt) integration drift
  // over ~10 ms (~1e-4 relative per 2 s of aggressive motion, measured in plant_test), far below 1e-5.
  EXPECT_LT(sim.max_rel_momentum_change, 1e-5);
}

TEST(Contact, NoForceWithoutPenetration) {
  auto s = impactScenario(1e-4);
  s.system.target.velocity_mps = {0, 0};  // parked 1 mm above the tip
  plant::Plant p(plant::describe(s));
  for (int k = 0; k < 1000; ++k) p.step();
  EXPECT_EQ(p.state().contact_force_N, 0.0);
}
