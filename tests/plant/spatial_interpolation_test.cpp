// plant::interpolate of spatial states (the frames between plant steps, the run's and a re-render's): its ends are the
// two states, an orientation moves along the great circle at a constant rate (slerp: a turn about a fixed axis is
// interpolated to the exact fraction of its angle), the shorter way round when the second quaternion is written with
// the opposite sign, unit to rounding even for a turn too small for sin θ; positions and angles linearly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/plant/spatial.hpp"

namespace ccsim::plant {
namespace {

Quat quat(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Quaterniond eig(const Quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
Eigen::Quaterniond turn(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

SpatialPlantState at(double t, double angle, double sign = 1) {
  const Eigen::Vector3d axis(0.3, -0.5, 0.8);
  SpatialPlantState s;
  s.t_s = t;
  Eigen::Quaterniond q = turn(angle, axis);
  if (sign < 0) q.coeffs() = -q.coeffs();  // the same rotation, written with the other sign
  s.base.orientation = quat(q);
  s.base.position_m = {t, 2 * t, -t};
  s.ee.orientation = quat(turn(2 * angle, Eigen::Vector3d::UnitZ()));
  s.link = {s.base, s.ee};
  s.joint_angle_rad = {angle, -angle};
  s.wheel_angle_rad = {10 * angle};
  s.contact_force_N = 100 * t;
  s.contact_moment_W_Nm = {t, -2 * t, 3 * t};
  s.kinetic_energy_J = 7 * t;  // not a pose: b's
  return s;
}

TEST(SpatialInterpolation, IsTheTwoStatesAtItsEndsAndSlerpsBetween) {
  const SpatialPlantState a = at(1.0, 0.3), b = at(2.0, 0.9);
  for (double u : {0.0, 1.0}) {
    const SpatialPlantState s = interpolate(a, b, u);
    const SpatialPlantState& end = u == 0 ? a : b;
    EXPECT_NEAR(s.t_s, end.t_s, 1e-15);
    EXPECT_LT(eig(s.base.orientation).angularDistance(eig(end.base.orientation)), 1e-14);
  }
  for (double u : {0.1, 0.25, 0.5, 0.9}) {
    SCOPED_TRACE(u);
    const SpatialPlantState s = interpolate(a, b, u);
    // 0.3 + u 0.6 about the fixed axis (rounding: ~1e-16 a component).
    EXPECT_LT(eig(s.base.orientation).angularDistance(turn(0.3 + 0.6 * u, Eigen::Vector3d(0.3, -0.5, 0.8))), 1e-14);
    EXPECT_LT(eig(s.ee.orientation).angularDistance(turn(2 * (0.3 + 0.6 * u), Eigen::Vector3d::UnitZ())), 1e-14);
    EXPECT_LT(eig(s.link[1].orientation).angularDistance(eig(s.ee.orientation)), 1e-14);
    EXPECT_NEAR(eig(s.base.orientation).norm(), 1.0, 1e-15);
    EXPECT_NEAR(s.t_s, 1 + u, 1e-15);
    EXPECT_NEAR(s.base.position_m[1], 2 * (1 + u), 1e-15);
    EXPECT_NEAR(s.joint_angle_rad[1], -(0.3 + 0.6 * u), 1e-15);
    EXPECT_NEAR(s.wheel_angle_rad[0], 10 * (0.3 + 0.6 * u), 1e-14);
    EXPECT_NEAR(s.contact_force_N, 100 * (1 + u), 1e-13);
    EXPECT_NEAR(s.contact_moment_W_Nm[1], -2 * (1 + u), 1e-15);
    EXPECT_EQ(s.kinetic_energy_J, b.kinetic_energy_J);
  }
}

TEST(SpatialInterpolation, TakesTheShorterWayAndStaysUnitForATinyTurn) {
  // b's quaternion negated: the same rotation; halfway is still 0.6 rad, not the long way round (π away).
  const SpatialPlantState a = at(0.0, 0.3), b = at(1.0, 0.9, -1);
  const SpatialPlantState half = interpolate(a, b, 0.5);
  EXPECT_LT(eig(half.base.orientation).angularDistance(turn(0.6, Eigen::Vector3d(0.3, -0.5, 0.8))), 1e-14);
  // A turn of 1e-9 rad in a step: below the slerp's threshold, the normalised blend; unit, finite, between the two.
  const SpatialPlantState c = at(0.0, 0.3), d = at(1.0, 0.3 + 1e-9);
  const SpatialPlantState mid = interpolate(c, d, 0.5);
  EXPECT_NEAR(eig(mid.base.orientation).norm(), 1.0, 1e-15);
  EXPECT_LT(eig(mid.base.orientation).angularDistance(turn(0.3 + 0.5e-9, Eigen::Vector3d(0.3, -0.5, 0.8))), 1e-14);
}

}  // namespace
}  // namespace ccsim::plant
