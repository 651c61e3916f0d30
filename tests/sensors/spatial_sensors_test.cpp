// The spatial sensors (docs/sensors.md, "Spatial sensors") against their definitions: exact readings when ideal,
// the hold of the attitude and the gyro between spacecraft ticks, the noise's statistics on every axis, the encoders'
// quantum, the gyro's bias integrated on the quaternion, determinism.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/scenario/load.hpp"
#include "ccsim/sensors/spatial_sensors.hpp"

using namespace ccsim;

namespace {

scenario::Scenario reach(const std::vector<scenario::Override>& o) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/reach_7dof.yaml", o).scenario;
}

Eigen::Quaterniond quat(const plant::Quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

plant::SpatialPlantState truth() {
  plant::SpatialPlantState s;
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()));
  s.base.position_m = {0.1, -0.2, 0.3};
  s.base.orientation = {qb.w(), qb.x(), qb.y(), qb.z()};
  s.base_velocity_mps = {0.001, -0.002, 0.003};
  s.base_angular_velocity_W_radps = {0.01, -0.02, 0.005};
  s.wheel_angle_rad = {0.1, 0.2, 0.3, 0.4};
  s.wheel_rate_radps = {10, -20, 30, -40};
  s.joint_angle_rad = {0.1234567, -1.0012345, 2.2, 0.3, -0.4, 0.5, 0.6};
  s.joint_rate_radps = {0.01, -0.02, 0.03, 0.04, -0.05, 0.06, 0.07};
  const Eigen::Quaterniond qe(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 0.2, -1).normalized()));
  s.ee.position_m = {3.6, 0.0, 3.0};
  s.ee.orientation = {qe.w(), qe.x(), qe.y(), qe.z()};
  return s;
}

// The rotation vector taking a to b, in a's axes: Log(a* b).
Eigen::Vector3d rotationBetween(const plant::Quat& a, const plant::Quat& b) {
  const Eigen::AngleAxisd aa(quat(a).conjugate() * quat(b));
  return aa.angle() * aa.axis();
}

}  // namespace

// Ideal sensors read the truth exactly, the gyro in the base's axes (R_WBᵀ ω_W); the attitude and the gyro are
// sampled on spacecraft ticks only and held in between.
TEST(SpatialSensors, IdealReadingsAreTheTruthAndTheAttitudeIsHeldBetweenSpacecraftTicks) {
  sensors::SpatialSensors sn(reach({{"sensors.noise=false"}}));
  ports::SpatialSensorReadings r;
  plant::SpatialPlantState s = truth();
  sn.sample(s, true, r);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(r.base_position_m[a], s.base.position_m[a]);
    EXPECT_EQ(r.ee_position_m[a], s.ee.position_m[a]);
  }
  EXPECT_EQ(r.joint_angle_rad, s.joint_angle_rad);
  EXPECT_EQ(r.wheel_rate_radps, s.wheel_rate_radps);
  const Eigen::Vector3d w_B = quat(s.base.orientation).conjugate() *
                              Eigen::Vector3d(s.base_angular_velocity_W_radps[0], s.base_angular_velocity_W_radps[1],
                                              s.base_angular_velocity_W_radps[2]);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.base_rate_B_radps[a], w_B(a), 1e-17);
  const plant::Quat held = s.base.orientation;
  const Eigen::Quaterniond turned = quat(s.base.orientation) * Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  s.base.orientation = {turned.w(), turned.x(), turned.y(), turned.z()};
  sn.sample(s, false, r);  // a manipulator tick only: the attitude is the last spacecraft tick's
  EXPECT_EQ(r.base_orientation, held);
  sn.sample(s, true, r);
  EXPECT_EQ(r.base_orientation, s.base.orientation);
}

// Table III on every axis: 20000 samples of a fixed state; the sample σ of a normal is within 3 % of σ, 6 standard
// errors (σ/√(2n) = 0.5 %): camera positions σ_p (base, EE, target), the EE's and the target's orientations turned by a
// rotation vector of σ_a per body-axis component, velocities with the eq. 77 σ of a first difference (√(2/ΔT²) σ_p,
// and √2 σ_a / ΔT for the target's angular velocity), joint and wheel rates √(2/ΔT² q²/12), the force σ_F; encoders on
// their quantum.
TEST(SpatialSensors, NoiseHasTableIIIsStatisticsOnEveryAxis) {
  const auto sc = reach({{"sensors.noise=true"}, {"sensors.encoder_resolution_rad=0.003"}});
  sensors::SpatialSensors sn(sc);
  ports::SpatialSensorReadings r;
  plant::SpatialPlantState s = truth();
  s.has_target = true;
  const Eigen::Quaterniond qt(Eigen::AngleAxisd(0.7, Eigen::Vector3d(-1, 0.3, 0.2).normalized()));
  s.target.position_m = {4.0, 1.0, 2.0};
  s.target.orientation = {qt.w(), qt.x(), qt.y(), qt.z()};
  s.target_velocity_mps = {0.001, 0.0, -0.002};
  s.target_angular_velocity_W_radps = {0.01, 0.02, -0.01};
  s.contact_force_W_N = {0.1, -0.2, 0.3};
  s.contact_moment_W_Nm = {0.01, 0.004, -0.02};
  const int n = 20000;
  // Sums of squared errors, by reading: each a 3-vector (one per axis) or a scalar in its first entry.
  enum { kBase, kEe, kTarget, kEeAngle, kTargetAngle, kBaseVel, kTargetVel, kTargetRate, kForce, kMoment, kJointRate,
         kWheel, kN };
  std::array<Eigen::Vector3d, kN> sum;
  for (auto& v : sum) v.setZero();
  auto add = [&](int which, const Eigen::Vector3d& e) { sum[static_cast<std::size_t>(which)] += e.cwiseProduct(e); };
  auto diff = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return Eigen::Vector3d(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  for (int k = 0; k < n; ++k) {
    sn.sample(s, false, r);
    add(kBase, diff(r.base_position_m, s.base.position_m));
    add(kEe, diff(r.ee_position_m, s.ee.position_m));
    add(kTarget, diff(r.target_position_m, s.target.position_m));
    add(kEeAngle, rotationBetween(s.ee.orientation, r.ee_orientation));
    add(kTargetAngle, rotationBetween(s.target.orientation, r.target_orientation));
    add(kBaseVel, diff(r.base_velocity_mps, s.base_velocity_mps));
    add(kTargetVel, diff(r.target_velocity_mps, s.target_velocity_mps));
    add(kTargetRate, diff(r.target_angular_velocity_W_radps, s.target_angular_velocity_W_radps));
    add(kForce, diff(r.contact_force_W_N, s.contact_force_W_N));
    add(kMoment, diff(r.contact_moment_W_Nm, s.contact_moment_W_Nm));
    add(kJointRate, Eigen::Vector3d(r.joint_rate_radps[2] - s.joint_rate_radps[2], 0, 0));
    add(kWheel, Eigen::Vector3d(r.wheel_rate_radps[1] - s.wheel_rate_radps[1], 0, 0));
    for (std::size_t j = 0; j < s.joint_angle_rad.size(); ++j) {
      const double steps = r.joint_angle_rad[j] / 0.003;
      ASSERT_NEAR(steps, std::round(steps), 1e-9);
      ASSERT_LE(std::fabs(r.joint_angle_rad[j] - s.joint_angle_rad[j]), 0.0015 + 1e-12);
    }
  }
  const double sp = sc.sensors.camera_position_sigma_m, sa = sc.sensors.camera_angle_sigma_rad;
  const double dT = sc.sensors.velocity_difference_period_s, q = 0.003, sf = sc.sensors.force_sigma_N;
  const double s_rate = std::sqrt(2.0 / (dT * dT) * q * q / 12);
  const std::array<double, kN> sigma{sp, sp, sp, sa, sa, std::sqrt(2.0) / dT * sp, std::sqrt(2.0) / dT * sp,
                                     std::sqrt(2.0) / dT * sa, sf, sc.sensors.moment_sigma_Nm, s_rate, s_rate};
  for (int w = 0; w < kN; ++w) {
    const int axes = w == kJointRate || w == kWheel ? 1 : 3;
    for (int a = 0; a < axes; ++a)
      EXPECT_NEAR(std::sqrt(sum[static_cast<std::size_t>(w)](a) / n) / sigma[static_cast<std::size_t>(w)], 1.0, 0.03)
          << "reading " << w << " axis " << a;
  }
}

// The gyro without noise but with a constant bias b (σ_v = σ_u = 0) on a base at rest: the attitude integrated from it
// turns by b t about the body's axes, exactly (the integration of a constant rate on the quaternion is exact): after
// 10 s at 100 Hz, Log(q0* q) = b · 10 s to round-off. The same seed gives the same readings, bit for bit.
TEST(SpatialSensors, TheGyrosBiasIsIntegratedOnTheQuaternionAndTheStreamIsSeeded) {
  const auto sc = reach({{"sensors.noise=true"}, {"sensors.gyro.rate_noise_radps_sqrt_s=0"},
                         {"sensors.gyro.bias_walk_radps_per_sqrt_s=0"}, {"sensors.gyro.initial_bias_deg_per_hr=36"}});
  sensors::SpatialSensors sn(sc);
  ports::SpatialSensorReadings r;
  plant::SpatialPlantState s = truth();
  s.base_angular_velocity_W_radps = {0, 0, 0};
  const double b = 36.0 / 3600 * M_PI / 180;  // rad/s on each axis
  for (int k = 0; k <= 1000; ++k) sn.sample(s, true, r);
  const Eigen::Vector3d turn = rotationBetween(s.base.orientation, r.base_orientation);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(turn(a), b * 10.0, 1e-12) << a;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.base_rate_B_radps[a], b, 1e-18);
  // Determinism: two sensor sets of the same seed, the same readings.
  const auto noisy = reach({{"sensors.noise=true"}});
  sensors::SpatialSensors one(noisy), two(noisy);
  ports::SpatialSensorReadings r1, r2;
  for (int k = 0; k < 100; ++k) {
    one.sample(truth(), k % 5 == 0, r1);
    two.sample(truth(), k % 5 == 0, r2);
  }
  EXPECT_EQ(r1.base_orientation, r2.base_orientation);
  EXPECT_EQ(r1.ee_position_m, r2.ee_position_m);
  EXPECT_EQ(r1.joint_rate_radps, r2.joint_rate_radps);
}
