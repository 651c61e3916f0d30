// The Bullet plant against independent truth: kinematics from Table I geometry, free-body motion,
// conservation of momentum under internal torques, determinism, divergence checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "panel_support.hpp"

using namespace ccsim;

namespace {

scenario::Scenario demo(const std::vector<scenario::Override>& o = {}) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

// EE from the scenario's geometry alone: joint 1 at r0 in the base frame, q = 0 along the base +y,
// relative joint angles counter-clockwise, link i spanning r_i + l_i.
std::array<double, 3> forwardKinematics(const scenario::Scenario& s, const plant::PlantState& st) {
  const double c = std::cos(st.base.angle_rad), sn = std::sin(st.base.angle_rad);
  const auto& r0 = s.system.arm.mount_m;
  double x = st.base.position_m[0] + c * r0[0] - sn * r0[1];
  double y = st.base.position_m[1] + sn * r0[0] + c * r0[1];
  double a = st.base.angle_rad + M_PI / 2;
  for (std::size_t i = 0; i < s.system.arm.links.size(); ++i) {
    a += st.joint_angle_rad[i];
    const double len = s.system.arm.links[i].joint_to_com_m + s.system.arm.links[i].com_to_next_m;
    x += len * std::cos(a);
    y += len * std::sin(a);
  }
  return {x, y, std::remainder(a, 2 * M_PI)};
}

}  // namespace

TEST(Plant, InitialStateFollowsTheScenario) {
  const auto s = demo();
  plant::Plant p(plant::describe(s));
  const auto& st = p.state();
  EXPECT_EQ(st.t_s, 0.0);
  ASSERT_EQ(st.joint_angle_rad.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(st.joint_angle_rad[i], s.system.arm.initial_angles_rad[i], 1e-15);
  // The start is the IK of the EE start (0.55, 0.41) m at 95 deg (angles rounded to 1e-3 deg: ~2e-5 m).
  EXPECT_NEAR(st.ee.position_m[0], 0.55, 2e-5);
  EXPECT_NEAR(st.ee.position_m[1], 0.41, 2e-5);
  EXPECT_NEAR(st.ee.angle_rad * 180 / M_PI, 95.0, 1e-3);
}

TEST(Plant, EndEffectorMatchesForwardKinematicsWhileMoving) {
  const auto s = demo();
  plant::Plant p(plant::describe(s));
  ports::ActuatorCommand cmd{{0.02}, {0.05, -0.03, 0.01}};
  p.setCommand(cmd);
  for (int k = 0; k < 5000; ++k) p.step();
  const auto& st = p.state();
  const auto fk = forwardKinematics(s, st);
  // Both are double-precision evaluations of the same chain: agreement to ~1e-12 m.
  EXPECT_NEAR(st.ee.position_m[0], fk[0], 1e-12);
  EXPECT_NEAR(st.ee.position_m[1], fk[1], 1e-12);
  EXPECT_NEAR(std::remainder(st.ee.angle_rad - fk[2], 2 * M_PI), 0.0, 1e-12);
  EXPECT_GT(std::fabs(st.base.angle_rad), 1e-4) << "the wheel torque should have turned the base";
}

TEST(Plant, FreeTargetMovesUniformly) {
  const auto s = demo({{"system.target.velocity_mps=[0.01, -0.02]"}, {"system.target.angular_velocity_dps=3"}});
  plant::Plant p(plant::describe(s));
  const int n = 20000;  // 2 s
  for (int k = 0; k < n; ++k) p.step();
  const double t = n * s.simulation.step_s;
  // No force on the target: x = x0 + v t, θ = θ0 + ω t, up to rounding accumulated over n steps:
  // n · ε · |x| ≈ 2e4 · 1.1e-16 · 1.2 ≈ 3e-12; 1e-11 allows for that, nothing more.
  EXPECT_NEAR(p.state().target.position_m[0], 0.0 + 0.01 * t, 1e-11);
  EXPECT_NEAR(p.state().target.position_m[1], 1.0895 - 0.02 * t, 1e-11);
  EXPECT_NEAR(p.state().target.angle_rad, 3.0 * M_PI / 180 * t, 1e-11);
}

namespace {

struct Drift {
  double linear = 0, angular = 0;  // max |ΔP| / max Σ|m v|, max |ΔL| / max Σ(|m r×v| + |I ω|)
};

// 2 s of sign-changing wheel and joint torques (internal: they cannot change the total momentum).
Drift momentumDrift(double step_s) {
  const auto s = demo({{"simulation.step_s=" + std::to_string(step_s)}, {"controller.manipulator_rate_hz=10"},
                       {"controller.spacecraft_rate_hz=10"}, {"system.base.velocity_mps=[0.01, 0.005]"},
                       {"system.base.angular_velocity_dps=1"}});
  plant::Plant p(plant::describe(s));
  const auto p0 = p.state().momentum_Ns;
  const double l0 = p.state().angular_momentum_z_Nms;
  double max_dp = 0, max_dl = 0, scale_p = 0, scale_l = 0;
  const long n = std::lround(2.0 / step_s);
  for (long k = 0; k < n; ++k) {
    const double phase = std::sin(10.0 * static_cast<double>(k) * step_s);
    p.setCommand(ports::ActuatorCommand{{0.05 * phase}, {0.2 * phase, -0.1 * phase, 0.05}});
    p.step();
    const auto& st = p.state();
    max_dp = std::max(max_dp, std::hypot(st.momentum_Ns[0] - p0[0], st.momentum_Ns[1] - p0[1]));
    max_dl = std::max(max_dl, std::fabs(st.angular_momentum_z_Nms - l0));
    scale_p = std::max(scale_p, st.momentum_scale_Ns);
    scale_l = std::max(scale_l, st.angular_momentum_scale_Nms);
  }
  return {max_dp / scale_p, max_dl / scale_l};
}

}  // namespace

TEST(Plant, MomentumDriftUnderInternalTorquesVanishesWithTheStep) {
  // Bullet integrates generalized coordinates with a first-order scheme, so momentum, evaluated body by
  // body from the plant's state, drifts by O(dt) even though every torque is internal. A bookkeeping error
  // (a wrong frame or velocity for one body) would not shrink with dt; the integrator's error halves.
  const Drift coarse = momentumDrift(1e-4);
  const Drift fine = momentumDrift(5e-5);
  EXPECT_NEAR(coarse.linear / fine.linear, 2.0, 0.2);
  EXPECT_NEAR(coarse.angular / fine.angular, 2.0, 0.2);
  RecordProperty("rel_drift_linear_dt1e-4", std::to_string(coarse.linear));
  RecordProperty("rel_drift_angular_dt1e-4", std::to_string(coarse.angular));
}

TEST(Plant, SameInputsGiveBitIdenticalStates) {
  const auto s = demo();
  plant::Plant a(plant::describe(s)), b(plant::describe(s));
  plant::test::stepTwins(a, b, 3000);
  EXPECT_EQ(a.state().ee.position_m, b.state().ee.position_m);
  EXPECT_EQ(a.state().joint_angle_rad, b.state().joint_angle_rad);
  EXPECT_EQ(a.state().angular_momentum_z_Nms, b.state().angular_momentum_z_Nms);
}

TEST(Plant, NonFiniteCommandIsRejectedBeforeItReachesThePlant) {
  plant::Plant p(plant::describe(demo()));
  try {
    p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, std::nan(""), 0.0}});
    FAIL() << "expected DivergenceError";
  } catch (const plant::DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 2 torque"), std::string::npos) << e.what();
  }
  EXPECT_THROW(p.setCommand(ports::ActuatorCommand{{0.0}, {0.0}}), std::invalid_argument);
}

TEST(Plant, AbsurdStateStopsWithTimeBodyAndCoordinate) {
  plant::Plant p(plant::describe(demo()));
  p.setCommand(ports::ActuatorCommand{{0.0}, {1e9, 0.0, 0.0}});  // an absurd torque on a 0.23 kg link
  try {
    for (int k = 0; k < 100; ++k) p.step();
    FAIL() << "expected DivergenceError";
  } catch (const plant::DivergenceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("simulation diverged at t = "), std::string::npos) << what;
    EXPECT_TRUE(what.find("joint") != std::string::npos || what.find("base") != std::string::npos) << what;
  }
}

// Every number of a PlantState, in a fixed order, for a bitwise comparison.
std::vector<double> flatten(const plant::PlantState& st) {
  std::vector<double> v{st.t_s, st.base.position_m[0], st.base.position_m[1], st.base.angle_rad,
                        st.base_velocity_mps[0], st.base_velocity_mps[1], st.base_rate_radps,
                        st.ee.position_m[0], st.ee.position_m[1], st.ee.angle_rad,
                        st.target.position_m[0], st.target.position_m[1], st.target.angle_rad,
                        st.target_velocity_mps[0], st.target_velocity_mps[1], st.target_rate_radps,
                        st.contact_force_N, st.contact_force_W_N[0], st.contact_force_W_N[1],
                        st.panel_tip_deflection_m, st.slosh_displacement_m[0], st.slosh_displacement_m[1],
                        st.slosh_velocity_mps[0], st.slosh_velocity_mps[1], st.momentum_Ns[0], st.momentum_Ns[1],
                        st.angular_momentum_z_Nms, st.momentum_scale_Ns, st.angular_momentum_scale_Nms};
  for (const auto* list : {&st.wheel_angle_rad, &st.wheel_rate_radps, &st.joint_angle_rad, &st.joint_rate_radps})
    v.insert(v.end(), list->begin(), list->end());
  for (const auto& p : st.link_com) v.insert(v.end(), {p.position_m[0], p.position_m[1], p.angle_rad});
  for (const auto& n : st.panel_nodes_m) v.insert(v.end(), n.begin(), n.end());
  return v;
}

// The rigid plant steps its multibodies with Bullet's Featherstone routines directly; btMultiBodyDynamicsWorld
// makes the same calls in the same order (plus collision, island and constraint passes that have nothing to do
// here). Bit for bit the same (memcmp: -0 and +0 differ) in every number of the state at every step, through
// two wheels (one with mass), initial velocities, joint torques, slosh springs and a contact that comes and goes.
TEST(Plant, DirectSteppingEqualsBulletsWorldStepBitForBit) {
  const double tip_y = 0.16 + 0.37 + 0.286 + 0.273;
  const auto s = demo({{"system.slosh.enabled=true"},
                       {"system.slosh.initial_displacement_m=[0.01, -0.005]"},
                       {"system.wheels=[{inertia_kgm2: 0.02, mass_kg: 0, initial_rate_dps: 170}, "
                        "{inertia_kgm2: 0.01, mass_kg: 0.5, initial_rate_dps: -60}]"},
                       {"system.base.velocity_mps=[0.001, -0.002]"},
                       {"system.arm.initial_angles_deg=[0, 0, 0]"},
                       {"system.target.position_m=[0.02, " + std::to_string(tip_y + 1e-3 + 0.379 / 2) + "]"},
                       {"system.target.velocity_mps=[0, -0.05]"},
                       {"system.target.angular_velocity_dps=5"}});
  ASSERT_EQ(s.system.wheels.size(), 2u);
  plant::Plant direct(plant::describe(s)), world(plant::describe(s), plant::PlantOptions{.step_through_world = true});
  int contact_steps = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * s.simulation.step_s;
    const ports::ActuatorCommand c{{0.02 * std::sin(3 * t), -0.01},
                                   {0.05 * std::sin(t), -0.04 * std::cos(2 * t), 0.03}};
    direct.setCommand(c);
    world.setCommand(c);
    direct.step();
    world.step();
    const std::vector<double> a = flatten(direct.state()), b = flatten(world.state());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "step " << k;
    contact_steps += direct.contactForce_N() > 0 ? 1 : 0;
  }
  // The contact was exercised (the stiff impact lasts ~9 ms, about 90 steps, of the 2 s) and the bodies parted.
  EXPECT_GT(contact_steps, 20);
  EXPECT_LT(contact_steps, 19000);
}
