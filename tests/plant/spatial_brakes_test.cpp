// The joint brakes on the spatial plant (docs/plant.md, "The spatial plant"; the planar plant's brakes, engine/plant/
// src/brakes.cpp, on the spatial multibody's arm): engaged their delay after the command, to the step; then every joint
// of the 7-joint arm held while the base tumbles and the wheels spin, the system's momentum unchanged by them (their
// rows are internal); a load above the holding torque slips, one below it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "spatial_support.hpp"

using namespace ccsim;

namespace {

// The 7-joint chaser moving off every symmetry (spatial_support.hpp), at 1 ms, with brakes of this holding torque.
plant::SpatialDescription braked(double holding_Nm, double engage_s) {
  plant::SpatialDescription d = test::moving(test::spatialScenario());
  d.step_s = 1e-3;
  d.brakes = plant::BrakesDescription{holding_Nm, engage_s};
  return d;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

// Commanded at t = 0 with a 30 ms delay: engaging (1) for 30 steps, engaged (2) at the 30th with its time, and stepped
// through the world from then on (their motors need its solver).
TEST(SpatialBrakes, EngageAfterTheirDelayToTheStep) {
  plant::SpatialPlant p(braked(3.0, 0.03));
  EXPECT_EQ(p.state().brake_state, 0);
  EXPECT_TRUE(p.stepsDirectly());
  p.setBrakes(true);
  for (int k = 1; k <= 30; ++k) {
    p.step();
    EXPECT_EQ(p.state().brake_state, k < 30 ? 1 : 2) << "step " << k;
  }
  EXPECT_NEAR(p.state().brake_engaged_time_s, 0.03, 1e-12);
  EXPECT_FALSE(p.stepsDirectly());
}

// Engaged at once with the arm swinging (joints up to 0.2 rad/s), the base tumbling and the wheels spinning: 3 N m stops
// the joints within a few steps (their momenta about the joints are ~1e-2 N m s against 3e-3 N m s a step) and, 50 ms
// on, holds them a million times slower than before (measured 1e-9 rad/s with the solver's 50 sweeps once braked; 7e-7
// with its default 10). The system's momentum changes only by the plant's own first-order drift: within 1e-4 of its
// scales over 1 s (measured 1.3e-5 and 3.1e-5 at 1 ms, five times the free chaser's: the stop's velocity jumps) and
// half of it at half the step (measured ratio 2.0), where a brake acting on the world would change it by its impulse,
// ~1e-2 N m s at any step.
TEST(SpatialBrakes, HoldTheArmWhileTheStackTumblesAndConserveMomentum) {
  double drift[2] = {0, 0};
  for (const int halving : {0, 1}) {
    plant::SpatialDescription d = braked(3.0, 0.0);
    d.step_s = halving ? 5e-4 : 1e-3;
    plant::SpatialPlant p(d);
    const auto s0 = p.state();
    const double rate_before = maxAbs(s0.joint_rate_radps);
    ASSERT_GT(rate_before, 0.05);
    p.setBrakes(true);
    double held = 0, dp = 0, dl = 0;
    const long n = std::lround(1.0 / d.step_s);
    for (long k = 0; k < n; ++k) {
      p.step();
      const auto st = p.state();
      if (p.time_s() >= 0.05) held = std::max(held, maxAbs(st.joint_rate_radps));
      for (int a = 0; a < 3; ++a) {
        dp = std::max(dp, std::fabs(st.momentum_Ns[a] - s0.momentum_Ns[a]));
        dl = std::max(dl, std::fabs(st.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]));
      }
    }
    const auto st = p.state();
    std::printf("spatial brakes, dt %.1e s: joints %.3g rad/s before, %.3g rad/s held; |dp| %.2e N s (scale %.2e), "
                "|dL| %.2e N m s (scale %.2e); base rate %.3g rad/s, wheel 1 %.3g rad/s\n", d.step_s, rate_before, held,
                dp, st.momentum_scale_Ns, dl, st.angular_momentum_scale_Nms,
                test::vec3(st.base_angular_velocity_W_radps).norm(), st.wheel_rate_radps[0]);
    EXPECT_EQ(st.brake_state, 2);
    EXPECT_LT(held, 1e-6 * rate_before);
    EXPECT_GT(test::vec3(st.base_angular_velocity_W_radps).norm(), 1e-3);  // the stack still tumbles
    EXPECT_LT(dp, 1e-4 * st.momentum_scale_Ns);
    EXPECT_LT(dl, 1e-4 * st.angular_momentum_scale_Nms);
    drift[halving] = dp / st.momentum_scale_Ns + dl / st.angular_momentum_scale_Nms;
  }
  EXPECT_GT(drift[0] / drift[1], 1.8);
}

// Joint 4 loaded with 0.05 N m against brakes of 0.02 N m slips (it turns by more than a milliradian in 0.5 s: measured
// 4.6 mrad), and against 0.1 N m it is held (under 1e-6 rad: the rows' Gauss-Seidel residual; measured 7.5e-9 rad).
// The chaser starts at rest here, so the load is the only motion.
TEST(SpatialBrakes, SlipWhenTheLoadExceedsTheHoldingTorque) {
  for (const double holding : {0.02, 0.1}) {
    plant::SpatialDescription d = braked(holding, 0.0);
    d.initial = plant::SpatialInitialState{};
    d.initial.joint_angle_rad = {0.3, -0.6, 0.4, 0.9, -0.2, 0.5, 0.1};
    plant::SpatialPlant p(d);
    p.setBrakes(true);
    for (int k = 0; k < 5; ++k) p.step();
    ASSERT_EQ(p.state().brake_state, 2);
    const double q0 = p.state().joint_angle_rad[3];
    std::vector<double> joints(d.links.size(), 0.0);
    joints[3] = 0.05;
    p.setTorques(std::vector<double>(d.wheels.size(), 0.0), joints);
    for (int k = 0; k < 500; ++k) p.step();
    const double moved = std::fabs(p.state().joint_angle_rad[3] - q0);
    std::printf("spatial brakes of %.2f N m under 0.05 N m: joint 4 moved %.3e rad in 0.5 s\n", holding, moved);
    if (holding < 0.05)
      EXPECT_GT(moved, 1e-3);
    else
      EXPECT_LT(moved, 1e-6);
  }
}
