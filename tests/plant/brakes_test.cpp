// The joint brakes (system.arm.brakes; docs/plant.md "Joint brakes") against independent truth: the engage delay in
// plant steps, joints that stop and stay stopped while the whole system's momentum stays what it was (the brakes act
// between links, so they are internal), and a brake that slips when the load exceeds its holding torque.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

scenario::Scenario braked(std::vector<scenario::Override> o) {
  o.push_back({"system.arm.brakes.enabled=true"});
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// The arm swung by joint torques for 0.3 s (joint rates ~0.1-1 rad/s), the wheel spinning, then the brakes commanded
// with the torques off.
void swing(plant::Plant& p, double dt) {
  p.setCommand(ports::ActuatorCommand{{0.01}, {0.05, -0.03, 0.01}});
  for (long k = 0; k < std::lround(0.3 / dt); ++k) p.step();
}

}  // namespace

TEST(JointBrakes, EngageAfterTheirDelayToTheStep) {
  const auto s = braked({{"system.arm.brakes.engage_time_s=0.03"}});
  const double dt = s.simulation.step_s;
  const long delay = std::lround(0.03 / dt);
  plant::Plant p(plant::describe(s));
  for (int k = 0; k < 10; ++k) p.step();  // commanded at step 10, t = 1 ms
  EXPECT_EQ(p.state().brake_state, 0);
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, false, true});
  EXPECT_EQ(p.state().brake_state, 1);
  for (long k = 0; k < delay - 1; ++k) p.step();
  EXPECT_EQ(p.state().brake_state, 1) << "engaged before engage_time_s";
  EXPECT_EQ(p.state().brake_engaged_time_s, -1);
  p.step();
  EXPECT_EQ(p.state().brake_state, 2);
  EXPECT_NEAR(p.state().brake_engaged_time_s, static_cast<double>(10 + delay) * dt, 1e-12);
  // Latched: a dropped command does not release them.
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, false, false});
  p.step();
  EXPECT_EQ(p.state().brake_state, 2);
}

struct Drift {
  double rate_before = 0, max_rate_held = 0, dl_Nms = 0, dp_Ns = 0, scale_l = 0, scale_p = 0;
};

// Swing, then 2 s with the torques off and the brakes commanded (brakes.enabled) or not.
Drift brakeAfterSwing(bool brakes) {
  auto s = braked({});
  s.system.arm.brakes.enabled = brakes;
  const double dt = s.simulation.step_s;
  plant::Plant p(plant::describe(s));
  swing(p, dt);
  Drift d;
  d.rate_before = maxAbs(p.state().joint_rate_radps);
  const auto p0 = p.state().momentum_Ns;
  const double l0 = p.state().angular_momentum_z_Nms;
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, false, true});
  const long engage = std::lround(s.system.arm.brakes.engage_time_s / dt);
  for (long k = 0; k < engage + std::lround(2.0 / dt); ++k) {
    p.step();
    const auto& st = p.state();
    d.dl_Nms = std::max(d.dl_Nms, std::fabs(st.angular_momentum_z_Nms - l0));
    d.dp_Ns = std::max(d.dp_Ns, std::hypot(st.momentum_Ns[0] - p0[0], st.momentum_Ns[1] - p0[1]));
    d.scale_l = std::max(d.scale_l, st.angular_momentum_scale_Nms);
    d.scale_p = std::max(d.scale_p, st.momentum_scale_Ns);
    // From 0.05 s after engaging: 3 N m stops these joints (~0.5 rad/s, ~0.03 kg m^2 about the joint) in ~5 ms.
    if (k >= engage + 500) d.max_rate_held = std::max(d.max_rate_held, maxAbs(st.joint_rate_radps));
  }
  if (brakes) {
    EXPECT_EQ(p.state().brake_state, 2);
  }
  return d;
}

TEST(JointBrakes, HoldTheJointsStillAndConserveMomentum) {
  const Drift held = brakeAfterSwing(true), free = brakeAfterSwing(false);
  ASSERT_GT(held.rate_before, 1e-2);
  for (const auto* d : {&held, &free})
    std::printf("%s: rate before %.3g rad/s, held %.3g rad/s, |dL| %.3g N m s (scale %.3g), |dp| %.3g N s (scale %.3g)\n",
                d == &held ? "braked" : "free", d->rate_before, d->max_rate_held, d->dl_Nms, d->scale_l, d->dp_Ns,
                d->scale_p);
  // Held: a million times slower than the swing.
  EXPECT_LT(held.max_rate_held, 1e-6 * held.rate_before) << "joint rates while held";
  // The brakes' rows are joint-space impulses between a link and its parent (internal): the momentum changes only by
  // the integrator's own first-order drift, the same order as the free twin's (whose arm keeps swinging). A brake
  // acting on the world would have changed it by its impulse, ~3 N m x 5 ms = 1.5e-2 N m s.
  EXPECT_LT(held.dl_Nms, 1e-3 * 1.5e-2) << "angular momentum through the braking";
  EXPECT_LT(held.dp_Ns, 1e-3 * 1.5e-2 / 0.5) << "linear momentum through the braking (impulse / ~0.5 m lever)";
}

TEST(JointBrakes, SlipWhenTheLoadExceedsTheHoldingTorque) {
  const auto s = braked({{"system.arm.brakes.holding_torque_Nm=0.02"}, {"system.arm.brakes.engage_time_s=0"}});
  const double dt = s.simulation.step_s;
  // Below the holding torque the joint stays held; above it, it turns.
  for (const double load : {0.01, 0.05}) {
    plant::Plant p(plant::describe(s));
    p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, false, true});
    for (int k = 0; k < 5; ++k) p.step();
    ASSERT_EQ(p.state().brake_state, 2);
    const double q0 = p.state().joint_angle_rad[2];
    p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, load}, false, true});
    for (long k = 0; k < std::lround(0.5 / dt); ++k) p.step();
    const double moved = std::fabs(p.state().joint_angle_rad[2] - q0);
    if (load < 0.02) {
      // Held: the rows' Gauss-Seidel residual lets it creep, measured 3.6e-8 rad in 0.5 s; a slip turns it by ~0.1 rad.
      EXPECT_LT(moved, 1e-6) << "load " << load << " N m below the holding torque";
    } else {
      // The net torque load - holding = 0.03 N m on link 3 (I = 0.007 kg m^2 about its CoM, ~0.026 about the joint)
      // turns it by ~0.1 rad in 0.5 s; anything above a milliradian is a slip.
      EXPECT_GT(moved, 1e-3) << "load " << load << " N m above the holding torque";
    }
  }
}
