// The plant's Description: the scenario adapter maps every key the plant reads, and a plant built from a
// hand-written Description (no scenario at all) obeys free-floating physics.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

scenario::Scenario load(const std::string& rel, const std::vector<scenario::Override>& o = {}) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/" + rel, o).scenario;
}

}  // namespace

// Every option on, every value distinct from its default: each lands in its field, unchanged.
TEST(PlantDescription, FromScenarioMapsEveryKey) {
  const auto s = load("scenarios/capture/moving_nonideal.yaml",
                      {{"system.panel.enabled=true"}, {"system.slosh.enabled=true"}, {"system.slosh.mass_kg=1.5"},
                       {"system.arm.brakes.enabled=true"}, {"system.arm.brakes.holding_torque_Nm=2.5"},
                       {"system.target.velocity_mps=[0.001,-0.002]"}, {"system.target.angular_velocity_dps=1.5"}});
  const auto d = plant::describe(s);
  const auto& sys = s.system;
  EXPECT_EQ(d.step_s, s.simulation.step_s);
  EXPECT_EQ(d.base.mass_kg, sys.base.mass_kg);
  EXPECT_EQ(d.base.inertia_kgm2, sys.base.inertia_kgm2);
  EXPECT_EQ(d.base.size_m, sys.base.size_m);
  EXPECT_EQ(d.base.position_m, sys.base.position_m);
  EXPECT_EQ(d.base.angle_rad, sys.base.angle_rad);
  EXPECT_EQ(d.base.velocity_mps, sys.base.velocity_mps);
  EXPECT_EQ(d.base.rate_radps, sys.base.angular_velocity_radps);
  ASSERT_EQ(d.wheels.size(), sys.wheels.size());
  for (std::size_t i = 0; i < d.wheels.size(); ++i) {
    EXPECT_EQ(d.wheels[i].spin_inertia_kgm2, sys.wheels[i].inertia_kgm2);
    EXPECT_EQ(d.wheels[i].mass_kg, sys.wheels[i].mass_kg);
    EXPECT_EQ(d.wheels[i].initial_rate_radps, sys.wheels[i].initial_rate_radps);
    EXPECT_EQ(d.wheels[i].max_torque_Nm, sys.wheels[i].max_torque_Nm);
    EXPECT_EQ(d.wheels[i].max_momentum_Nms, sys.wheels[i].max_momentum_Nms);
  }
  EXPECT_EQ(d.arm.mount_m, sys.arm.mount_m);
  EXPECT_EQ(d.arm.initial_angles_rad, sys.arm.initial_angles_rad);
  ASSERT_EQ(d.arm.links.size(), sys.arm.links.size());
  for (std::size_t i = 0; i < d.arm.links.size(); ++i) {
    EXPECT_EQ(d.arm.links[i].mass_kg, sys.arm.links[i].mass_kg);
    EXPECT_EQ(d.arm.links[i].inertia_kgm2, sys.arm.links[i].inertia_kgm2);
    EXPECT_EQ(d.arm.links[i].joint_to_com_m, sys.arm.links[i].joint_to_com_m);
    EXPECT_EQ(d.arm.links[i].com_to_next_m, sys.arm.links[i].com_to_next_m);
    EXPECT_EQ(d.arm.links[i].max_torque_Nm, sys.arm.links[i].max_torque_Nm);
  }
  EXPECT_EQ(d.target.body.mass_kg, sys.target.mass_kg);
  EXPECT_EQ(d.target.body.size_m, sys.target.size_m);
  EXPECT_EQ(d.target.body.velocity_mps, (plant::Vec2{0.001, -0.002}));
  EXPECT_NEAR(d.target.body.rate_radps, 1.5 * M_PI / 180, 1e-15);
  EXPECT_EQ(d.target.fixture_point_m, sys.target.contact_point_m);
  EXPECT_EQ(d.target.fixture_normal, sys.target.contact_normal);
  EXPECT_EQ(d.contact.stiffness_Npm, sys.contact.stiffness_Npm);
  EXPECT_EQ(d.contact.damping_Nspm, sys.contact.damping_Nspm);
  ASSERT_TRUE(d.panel && d.slosh && d.gripper && d.brakes);
  EXPECT_EQ(d.panel->bays, sys.panel.bays);
  EXPECT_EQ(d.panel->youngs_modulus_Pa, sys.panel.youngs_modulus_Pa);
  EXPECT_EQ(d.panel->mount_m, sys.panel.mount_m);
  EXPECT_EQ(d.slosh->mass_kg, 1.5);
  EXPECT_EQ(d.slosh->included_in_base_mass, sys.slosh.included_in_base_mass);
  EXPECT_EQ(d.gripper->closing_time_s, sys.gripper.closing_time_s);
  EXPECT_EQ(d.gripper->capture_radius_m, sys.gripper.capture_radius_m);
  EXPECT_EQ(d.brakes->holding_torque_Nm, 2.5);
  EXPECT_EQ(d.drive_limits, sys.actuators.limits);
}

TEST(PlantDescription, DisabledOptionsAreAbsent) {
  const auto d = plant::describe(load("scenarios/paper/fig5b_ccc_nonideal.yaml", {{"system.panel.enabled=false"},
                                                                                 {"system.slosh.enabled=false"}}));
  EXPECT_FALSE(d.panel);
  EXPECT_FALSE(d.slosh);
  EXPECT_FALSE(d.gripper);
  EXPECT_FALSE(d.brakes);
}

// No scenario: a two-link chaser with one wheel, spinning and swinging, with no command, and a free target.
namespace {

struct Drift {
  double linear = 0, angular = 0;  // relative to the momentum scales
  plant::PlantState end;
};

Drift freeMotion(double step_s) {
  plant::Description d;
  d.step_s = step_s;
  d.base = {100.0, 10.0, {0.4, 0.4}, {0.1, -0.2}, 0.3, {0.01, 0.02}, 0.05};
  d.wheels = {{0.01, 0.5, 20.0, 0.1, 1.0}};
  d.arm.mount_m = {0.0, 0.2};
  d.arm.links = {{2.0, 0.02, 0.2, 0.2, 3.0}, {1.0, 0.01, 0.15, 0.15, 3.0}};
  d.arm.initial_angles_rad = {0.4, -0.8};
  d.target.body = {50.0, 4.0, {0.3, 0.3}, {3.0, 3.0}, 0.0, {0.003, -0.001}, 0.02};
  d.contact = {1e6, 100};
  plant::Plant p(d);
  const auto s0 = p.state();
  const long n = std::lround(2.0 / step_s);
  for (long k = 0; k < n; ++k) p.step();
  Drift r;
  r.end = p.state();
  r.linear = std::hypot(r.end.momentum_Ns[0] - s0.momentum_Ns[0], r.end.momentum_Ns[1] - s0.momentum_Ns[1]) /
             s0.momentum_scale_Ns;
  r.angular = std::fabs(r.end.angular_momentum_z_Nms - s0.angular_momentum_z_Nms) / s0.angular_momentum_scale_Nms;
  return r;
}

}  // namespace

// Nothing acts from outside, so the total momentum is constant; Bullet's first-order integrator makes the body-by-body
// totals drift by O(dt) (Plant.MomentumDriftUnderInternalTorquesVanishesWithTheStep), so the drift halves with the
// step, where a body the description lost or misplaced would leave an error that does not shrink. The free target
// moves in a straight line at its velocity: x = x0 + v t, where each step's x += v dt rounds by up to one ulp of x
// (N steps: at most N · 2.2e-16 · |x| ≈ 1.3e-11 m at x ≈ 3 m, N = 20000).
TEST(PlantDescription, HandWrittenDescriptionConservesMomentumToFirstOrder) {
  const Drift coarse = freeMotion(1e-4), fine = freeMotion(5e-5);
  EXPECT_NEAR(coarse.linear / fine.linear, 2.0, 0.2);
  EXPECT_NEAR(coarse.angular / fine.angular, 2.0, 0.2);
  const auto& s1 = coarse.end;
  EXPECT_NEAR(s1.t_s, 2.0, 1e-12);
  const double roundoff_m = 20000 * 2.2e-16 * 3.0;
  EXPECT_NEAR(s1.target.position_m[0], 3.0 + 0.003 * 2.0, roundoff_m);
  EXPECT_NEAR(s1.target.position_m[1], 3.0 - 0.001 * 2.0, roundoff_m);
  EXPECT_NEAR(s1.target.angle_rad, 0.04, 20000 * 2.2e-16 * 0.04);
  RecordProperty("rel_drift_linear_dt1e-4", std::to_string(coarse.linear));
  RecordProperty("rel_drift_angular_dt1e-4", std::to_string(coarse.angular));
}
