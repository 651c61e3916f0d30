// The fuel slosh mass against the analytic spring-mass-damper: frequency and damping ratio on a very
// heavy base, momentum through the slosh, the base-mass decision, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "oscillation.hpp"

using namespace ccsim;

namespace {

scenario::Scenario demo(std::vector<scenario::Override> o) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

double chaserRigidMass(const scenario::System& s) {  // base + wheels + links, as the scenario states them
  double m = s.base.mass_kg;
  for (const auto& w : s.wheels) m += w.mass_kg;
  for (const auto& l : s.arm.links) m += l.mass_kg;
  return m;
}

}  // namespace

TEST(Slosh, FrequencyAndDampingRatioMatchTheAnalyticTwoBodyOscillator) {
  // A 1e6 kg base: the slosh mass oscillates against it as against the reduced mass μ = m M / (m + M).
  const auto s = demo({{"simulation.step_s=1e-3"}, {"controller.manipulator_rate_hz=1000"},
                       {"controller.spacecraft_rate_hz=1000"}, {"system.base.mass_kg=1e6"},
                       {"system.base.inertia_kgm2=1e6"}, {"system.slosh.enabled=true"},
                       {"system.slosh.initial_displacement_m=[0.02, 0]"}});
  const auto& sl = s.system.slosh;
  const double big_m = chaserRigidMass(s.system) - sl.mass_kg;  // included: the rigid rest carries M - m
  const double mu = sl.mass_kg * big_m / (sl.mass_kg + big_m);
  const double omega_n = std::sqrt(sl.stiffness_Npm / mu);
  const double zeta = sl.damping_Nspm / (2 * std::sqrt(sl.stiffness_Npm * mu));
  const double period = 2 * M_PI / (omega_n * std::sqrt(1 - zeta * zeta));
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  std::vector<double> x;
  const int n = static_cast<int>(std::lround(4.2 * period / s.simulation.step_s));
  for (int k = 0; k < n; ++k) {
    x.push_back(p.state().slosh_displacement_m[0]);
    p.step();
  }
  EXPECT_NEAR(p.state().slosh_displacement_m[1], 0.0, 1e-12);  // the heavy base barely turns
  const auto osc = plant::test::measureOscillation(x, s.simulation.step_s);
  ASSERT_GE(osc.crossings, 8);
  EXPECT_NEAR(osc.period_s / period, 1.0, 0.01);
  EXPECT_NEAR(osc.damping_ratio / zeta, 1.0, 0.01);
  RecordProperty("period_rel_error", std::to_string(osc.period_s / period - 1));
  RecordProperty("damping_ratio_rel_error", std::to_string(osc.damping_ratio / zeta - 1));
  std::printf("slosh: period %.6f s (analytic %.6f, rel %.2e), zeta %.6f (analytic %.6f, rel %.2e)\n", osc.period_s,
              period, osc.period_s / period - 1, osc.damping_ratio, zeta, osc.damping_ratio / zeta - 1);
}

TEST(Slosh, MomentumOfBasePlusSloshIsConserved) {
  // Table I base, floating: the slosh force is internal, so the totals (which include m_s) stay constant.
  const auto s = demo({{"system.slosh.enabled=true"}, {"system.slosh.initial_displacement_m=[0.05, -0.03]"},
                       {"system.base.velocity_mps=[0.01, 0.02]"}, {"system.base.angular_velocity_dps=2"},
                       {"system.slosh.stiffness_Npm=41"}});  // 100x stiffer: many periods in 5 s
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  const auto p0 = p.state().momentum_Ns;
  const double l0 = p.state().angular_momentum_z_Nms;
  double dp = 0, dl = 0, moved = 0;
  for (int k = 0; k < 50000; ++k) {
    p.step();
    const auto& st = p.state();
    dp = std::max(dp, std::hypot(st.momentum_Ns[0] - p0[0], st.momentum_Ns[1] - p0[1]));
    dl = std::max(dl, std::fabs(st.angular_momentum_z_Nms - l0));
    moved = std::max(moved, std::fabs(st.slosh_displacement_m[0] + 0.05));
  }
  EXPECT_GT(moved, 0.05) << "the slosh mass should have oscillated";
  const double scale_p = p.state().momentum_scale_Ns, scale_l = p.state().angular_momentum_scale_Nms;
  // The spring force is internal; what remains is Bullet's first-order drift of a turning multibody,
  // O(dt) (Plant.MomentumDriftUnderInternalTorquesVanishesWithTheStep): measured ~3e-6 and ~9e-6 over 5 s.
  EXPECT_LT(dp / scale_p, 5e-5);
  EXPECT_LT(dl / scale_l, 5e-5);
  std::printf("slosh momentum: rel linear drift %.2e, rel angular drift %.2e\n", dp / scale_p, dl / scale_l);
}

TEST(Slosh, IncludedInBaseMassKeepsTheChaserTotalAsTableOne) {
  // With the slosh at rest and the base moving at v, the total momentum is (total mass) v.
  for (const bool included : {true, false}) {
    const auto s = demo({{"system.slosh.enabled=true"}, {"system.base.velocity_mps=[0.1, 0]"},
                         {"system.slosh.included_in_base_mass=" + std::string(included ? "true" : "false")}});
    plant::Plant p(plant::describe(s));
    const double expected = chaserRigidMass(s.system) + (included ? 0.0 : s.system.slosh.mass_kg);
    EXPECT_NEAR(p.state().momentum_Ns[0] / 0.1, expected, 1e-12) << "included = " << included;
  }
}

TEST(Slosh, OffByDefaultAndStateIsZero) {
  plant::Plant p(plant::describe(demo({})));
  p.step();
  EXPECT_EQ(p.state().slosh_displacement_m, (std::array<double, 2>{0, 0}));
  EXPECT_TRUE(p.state().panel_nodes_m.empty());
}
