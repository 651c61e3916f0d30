// The spatial plant's drives (system.actuators.limits, the planar plant's Actuators on the spatial multibody): a
// joint's torque clamped at its limit is the limit itself, bit for bit; a wheel stops being driven at its momentum
// capacity; a limit of 0 does not limit.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/plant/spatial.hpp"
#include "spatial_support.hpp"

using namespace ccsim;

namespace {

plant::SpatialDescription limited() {
  plant::SpatialDescription d = test::moving(test::spatialScenario());
  d.step_s = 1e-3;
  d.drive_limits = true;
  d.links[0].max_torque_Nm = 0.5;
  d.wheels[0].max_torque_Nm = 0.2;
  d.wheels[0].max_momentum_Nms = 0.02 * 50;  // spin inertia 0.02 kg m²: 50 rad/s relative to the base
  return d;
}

}  // namespace

// Joint 1 commanded 2 N m against a 0.5 N m limit moves exactly as an unlimited plant commanded 0.5 N m (the same
// torque reaches Bullet); its flag is up and the applied torque is the limit; joint 2 (limit 0) passes 3 N m.
TEST(SpatialDrives, AJointsTorqueIsClampedAtItsLimit) {
  plant::SpatialPlant a(limited());
  plant::SpatialDescription free = limited();
  free.drive_limits = false;
  plant::SpatialPlant b(free);
  a.setTorques({0, 0, 0, 0}, {2.0, 3.0, 0, 0, 0, 0, 0});
  b.setTorques({0, 0, 0, 0}, {0.5, 3.0, 0, 0, 0, 0, 0});
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
  }
  const auto sa = a.state(), sb = b.state();
  EXPECT_EQ(sa.joint_angle_rad, sb.joint_angle_rad);
  EXPECT_EQ(sa.joint_rate_radps, sb.joint_rate_radps);
  EXPECT_TRUE(sa.joint_torque_saturated[0]);
  EXPECT_FALSE(sa.joint_torque_saturated[1]);
  EXPECT_EQ(sa.joint_torque_applied_Nm[0], 0.5);
  EXPECT_EQ(sa.joint_torque_applied_Nm[1], 3.0);
}

// Wheel 1 driven by 0.2 N m (its limit) from 20 rad/s: its rate relative to the base rises to the 50 rad/s of its
// momentum capacity and stops there, within one step's increment (0.2 / 0.02 · 1 ms = 0.01 rad/s, with the base's
// coupling); the speed flag is then up, and a torque that slows it passes.
TEST(SpatialDrives, AWheelStopsAtItsMomentumCapacity) {
  plant::SpatialDescription d = limited();
  d.initial.base_angular_velocity_W_radps = {0, 0, 0};
  plant::SpatialPlant p(d);
  p.setTorques({0.5, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0});  // 0.5 asked, 0.2 delivered
  double peak = 0;
  for (int k = 0; k < 6000; ++k) {
    p.step();
    peak = std::max(peak, p.state().wheel_rate_radps[0]);
  }
  const auto st = p.state();
  EXPECT_TRUE(st.wheel_torque_saturated[0]);
  EXPECT_TRUE(st.wheel_speed_saturated[0]);
  EXPECT_EQ(st.wheel_torque_applied_Nm[0], 0.0);  // at the limit: nothing drives it further
  EXPECT_GE(peak, 50.0);
  EXPECT_LT(peak, 50.0 + 0.02);
  p.setTorques({-0.1, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0});
  p.step();
  EXPECT_FALSE(p.state().wheel_speed_saturated[0]);
  EXPECT_EQ(p.state().wheel_torque_applied_Nm[0], -0.1);
}
