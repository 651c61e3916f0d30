// The flexible panel (a two-chord truss soft body) against Euler–Bernoulli and conservation laws:
// cantilever frequency on a very heavy base, momentum of base + panel when the base floats, rest shape,
// determinism with panel and slosh together.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "oscillation.hpp"
#include "panel_support.hpp"

using namespace ccsim;
using plant::test::eulerBernoulliF1;
using plant::test::panelScenario;

TEST(Panel, StiffCantileverFrequencyMatchesEulerBernoulli) {
  // E x 100: f1 x 10 (0.428 Hz); the truss discretisation error does not depend on E (same geometry), so this
  // checks the mapping the slow test checks on the paper panel. 3.2 periods (7.5 s): past the 4.7 s where the
  // N = 20 truss, without the in-plane projection, buckles out of plane and drifts (docs/plant.md), so the
  // oscillation must stay clean.
  for (const int bays : {10, 20}) {
    const auto s = panelScenario({{"system.panel.youngs_modulus_Pa=15.0e8"},
                                  {"system.panel.bays=" + std::to_string(bays)}}, true);
    const double rel = plant::test::expectEulerBernoulliFrequency(s, "stiff panel, N = " + std::to_string(bays));
    RecordProperty("rel_error_N" + std::to_string(bays), std::to_string(rel));
  }
}

TEST(Panel, StartsAtItsRestShapeAndStaysThereWithoutExcitation) {
  const auto s = panelScenario({}, true, 0.0);
  plant::Plant p(plant::describe(s));
  const auto& pn = s.system.panel;
  ASSERT_EQ(p.state().panel_nodes_m.size(), static_cast<std::size_t>(2 * (pn.bays + 1)));
  // Geometry: the tip pair L from the mount along the panel axis (180 deg: along -x), d apart.
  const auto& tip_a = p.state().panel_nodes_m[2 * pn.bays];
  EXPECT_NEAR(tip_a[0], s.system.panel.mount_m[0] - pn.length_m, 1e-12);
  EXPECT_NEAR(tip_a[1], -pn.chord_spacing_m / 2, 1e-12);  // +normal of the -x axis is -y
  for (int k = 0; k < 2000; ++k) p.step();
  EXPECT_NEAR(p.state().panel_tip_deflection_m, 0.0, 1e-12);
}

TEST(Panel, MomentumOfFloatingBasePlusPanelIsConstantAfterTheAnchorStep) {
  // Table I base floating, the panel's tip moving: the base reacts; the totals include every panel node.
  const auto s = panelScenario({{"system.base.velocity_mps=[0.01, 0]"}}, false, 0.02);
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}});
  p.step();  // the anchors make the root nodes follow the base: a one-step jump of the totals
  const auto p1 = p.state().momentum_Ns;
  const double l1 = p.state().angular_momentum_z_Nms;
  double dp = 0, dl = 0, base_rate = 0;
  for (int k = 0; k < 30000; ++k) {
    p.step();
    const auto& st = p.state();
    dp = std::max(dp, std::hypot(st.momentum_Ns[0] - p1[0], st.momentum_Ns[1] - p1[1]));
    dl = std::max(dl, std::fabs(st.angular_momentum_z_Nms - l1));
    base_rate = std::max(base_rate, std::fabs(st.base_rate_radps));
  }
  EXPECT_GT(base_rate, 1e-4) << "the base should react to the panel";
  const double scale_p = p.state().momentum_scale_Ns, scale_l = p.state().angular_momentum_scale_Nms;
  std::printf("panel momentum over 3 s: |dP| %.3e N s (rel %.2e), |dL| %.3e N m s (rel %.2e)\n", dp, dp / scale_p, dl,
              dl / scale_l);
  EXPECT_LT(dp / scale_p, 1e-4);
  EXPECT_LT(dl / scale_l, 1e-4);
}

TEST(Panel, SameInputsGiveBitIdenticalStatesWithPanelAndSlosh) {
  const auto s = panelScenario({{"system.slosh.enabled=true"}, {"system.slosh.initial_displacement_m=[0.01, 0.02]"}},
                               false, 0.01);
  plant::Plant a(plant::describe(s)), b(plant::describe(s));
  plant::test::stepTwins(a, b, 3000);
  EXPECT_EQ(a.state().panel_nodes_m, b.state().panel_nodes_m);
  EXPECT_EQ(a.state().slosh_displacement_m, b.state().slosh_displacement_m);
  EXPECT_EQ(a.state().ee.position_m, b.state().ee.position_m);
  EXPECT_EQ(a.state().angular_momentum_z_Nms, b.state().angular_momentum_z_Nms);
}

