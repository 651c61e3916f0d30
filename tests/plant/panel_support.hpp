#pragma once
// Shared by the panel tests: scenarios with the panel on, the Euler–Bernoulli truth, and a measurement
// of the panel's period from the tip deflection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "oscillation.hpp"

namespace ccsim::plant::test {

// The demo scenario with the panel on; heavy: a 1e6 kg base (a fixed cantilever root, for the frequency).
inline scenario::Scenario panelScenario(std::vector<scenario::Override> o, bool heavy, double tip_velocity_mps = 0.01) {
  o.insert(o.begin(), {{"system.panel.enabled=true"},
                       {"system.panel.initial_tip_velocity_mps=" + std::to_string(tip_velocity_mps)}});
  if (heavy) {
    o.push_back({"system.base.mass_kg=1e6"});
    o.push_back({"system.base.inertia_kgm2=1e6"});
  }
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

// First cantilever bending frequency (Hz): (β1 L)² / (2π) · sqrt(E I / (ρ A L⁴)), I = H W³ / 12, A = H W.
inline double eulerBernoulliF1(const scenario::Panel& p) {
  const double beta1_l = 1.8751040687119611;
  const double inertia_m4 = p.height_m * std::pow(p.thickness_m, 3) / 12;
  const double area_m2 = p.height_m * p.thickness_m;
  return beta1_l * beta1_l / (2 * M_PI) *
         std::sqrt(p.youngs_modulus_Pa * inertia_m4 / (p.density_kgpm3 * area_m2 * std::pow(p.length_m, 4)));
}

inline Oscillation measurePanel(const scenario::Scenario& s, double duration_s) {
  Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  std::vector<double> tip;
  const long n = std::lround(duration_s / s.simulation.step_s);
  for (long k = 0; k < n; ++k) {
    p.step();
    tip.push_back(p.state().panel_tip_deflection_m);
  }
  return measureOscillation(tip, s.simulation.step_s);
}

// A clean oscillation over `periods` periods: every zero crossing there (no drift stops them), about zero (the
// mean over whole periods), and no growth or decay of the peaks beyond the implicit step's damping (2π²·f·dt per
// period: 8e-4 at 0.43 Hz and dt = 1e-4). Before the out-of-plane fix (docs/plant.md) the tip drifted away after a few periods.
inline void expectCleanOscillation(const Oscillation& osc, double periods, const std::string& what,
                                   double peak_tolerance = 0.02) {
  EXPECT_GE(osc.crossings, static_cast<int>(2 * periods) - 1) << what;
  EXPECT_LT(std::fabs(osc.mean), 0.02 * osc.first_peak) << what;
  EXPECT_NEAR(osc.last_peak / osc.first_peak, 1.0, peak_tolerance) << what;
}

// The cantilevered panel's first bending frequency over 3.2 periods against Euler–Bernoulli (within 1 %), with a
// clean oscillation; prints and records the numbers. Returns the relative error.
inline double expectEulerBernoulliFrequency(const scenario::Scenario& s, const std::string& label) {
  const double f1 = eulerBernoulliF1(s.system.panel);
  const double periods = 3.2;
  const auto osc = measurePanel(s, periods / f1);
  EXPECT_GE(osc.crossings, 6) << label;
  expectCleanOscillation(osc, periods, label);
  const double rel = 1.0 / (osc.period_s * f1) - 1.0;
  EXPECT_NEAR(rel, 0.0, 0.01) << label;
  std::printf("%s: f = %.6f Hz, Euler-Bernoulli %.6f Hz, rel %+.3e; %d crossings, mean %.1e m, peaks %.4e -> %.4e m\n",
              label.c_str(), 1.0 / osc.period_s, f1, rel, osc.crossings, osc.mean, osc.first_peak, osc.last_peak);
  return rel;
}

// Steps two plants with the same changing commands (a determinism check compares them afterwards).
inline void stepTwins(Plant& a, Plant& b, int steps) {
  for (int k = 0; k < steps; ++k) {
    const ports::ActuatorCommand cmd{{0.01 * std::cos(k * 0.01)}, {0.1, -0.05 * std::sin(k * 0.02), 0.02}};
    a.setCommand(cmd);
    b.setCommand(cmd);
    a.step();
    b.step();
  }
}

}  // namespace ccsim::plant::test
