// The spatial plant (Bullet, 3-D) against the controller's own model (engine/model, built independently from the
// same scenario): kinematics, momentum and the mass properties they imply; conservation in torque-free motion;
// Bullet's defaults that would clip a fast wheel.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/load.hpp"
#include "spatial_support.hpp"

using namespace ccsim;
using test::modelState;
using test::moving;
using test::rotation;
using test::spatialScenario;

namespace {

// A rigid grasp: the target's pose relative to the last link within a micrometre and a microradian while the arm is
// driven (Bullet's constraint solve, 10 Gauss-Seidel sweeps, warm started, at 1e-4 s: measured 3.6e-8 m, 2e-8 rad).
constexpr double kGraspDrift_m = 1e-6, kGraspDrift_rad = 1e-6;

}  // namespace

// The plant's state read back is the state it was given (base pose and twist through the principal frame and back),
// and every link frame and the EE are where the model's forward kinematics put them. Round-off of a few rotations
// composed: 1e-12 m and 1e-12 in the rotation matrices' entries.
TEST(SpatialPlant, KinematicsMatchTheModelsForwardKinematics) {
  const auto s = spatialScenario();
  const plant::SpatialDescription d = moving(s);
  const plant::SpatialPlant p(d);
  const auto st = p.state();
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(st.base.position_m[a], d.initial.base_position_m[a], 1e-12);
    EXPECT_NEAR(st.base_velocity_mps[a], d.initial.base_velocity_mps[a], 1e-12);
    EXPECT_NEAR(st.base_angular_velocity_W_radps[a], d.initial.base_angular_velocity_W_radps[a], 1e-12);
  }
  EXPECT_LT((rotation(st.base.orientation) - rotation(d.initial.base_orientation)).cwiseAbs().maxCoeff(), 1e-12);
  const model::Model m = model::Model::build(model::describe(s.system));
  model::Data data(m);
  const model::State x = modelState(st);
  model::forwardKinematics(m, data, x);
  ASSERT_EQ(st.link.size(), data.T_WL.size());
  for (std::size_t i = 0; i < st.link.size(); ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(st.link[i].position_m[a], data.T_WL[i].translation()(a), 1e-12) << i;
    EXPECT_LT((rotation(st.link[i].orientation) - data.T_WL[i].rotation()).cwiseAbs().maxCoeff(), 1e-12) << i;
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(st.ee.position_m[a], data.p_WE(a), 1e-12);
  EXPECT_LT((rotation(st.ee.orientation) - data.T_WE.rotation()).cwiseAbs().maxCoeff(), 1e-12);
}

// The momentum the plant sums from Bullet's bodies equals the model's from the same state: the masses, tensors
// (the base's has a product of inertia: built on its principal axes), CoMs and velocities agree. The massless-wheel
// placeholders do not arise here (every wheel has 1 kg); round-off only: 1e-12 of the scales.
TEST(SpatialPlant, MomentumMatchesTheModels) {
  const auto s = spatialScenario();
  const plant::SpatialPlant p(moving(s));
  const auto st = p.state();
  const model::Model m = model::Model::build(model::describe(s.system));
  model::Data data(m);
  const model::Momentum h = model::momentum(m, data, modelState(st));
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(st.momentum_Ns[a], h.linear_Ns(a), 1e-12 * st.momentum_scale_Ns) << a;
    EXPECT_NEAR(st.angular_momentum_Nms[a], h.angular_Nms(a), 1e-12 * st.angular_momentum_scale_Nms) << a;
  }
}

namespace {

struct Drift {
  double linear = 0, angular = 0;  // the largest relative drift over the run
};

Drift torqueFree(double step_s) {
  plant::SpatialDescription d = moving(spatialScenario());
  d.step_s = step_s;
  plant::SpatialPlant p(d);
  const auto s0 = p.state();
  Drift r;
  const long n = std::lround(2.0 / step_s);
  for (long k = 0; k < n; ++k) {
    p.step();
    if ((k + 1) % 100 != 0) continue;
    const auto s = p.state();
    double dp = 0, dl = 0;
    for (int a = 0; a < 3; ++a) {
      dp = std::max(dp, std::fabs(s.momentum_Ns[a] - s0.momentum_Ns[a]));
      dl = std::max(dl, std::fabs(s.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]));
    }
    r.linear = std::max(r.linear, dp / s0.momentum_scale_Ns);
    r.angular = std::max(r.angular, dl / s0.angular_momentum_scale_Nms);
  }
  return r;
}

}  // namespace

// No torque: the momentum is constant. Bullet's first-order integrator makes the body-by-body totals drift by O(dt),
// so the drift halves with the step; a body lost from the sum, or a wrong frame, would not shrink with it.
TEST(SpatialPlant, TorqueFreeMotionConservesMomentumToFirstOrder) {
  const Drift coarse = torqueFree(1e-3), fine = torqueFree(5e-4);
  EXPECT_NEAR(coarse.linear / fine.linear, 2.0, 0.3) << coarse.linear << " " << fine.linear;
  EXPECT_NEAR(coarse.angular / fine.angular, 2.0, 0.3) << coarse.angular << " " << fine.angular;
  RecordProperty("rel_drift_linear_dt1e-3", std::to_string(coarse.linear));
  RecordProperty("rel_drift_angular_dt1e-3", std::to_string(coarse.angular));
}

// A wheel at 300 rad/s (2865 rpm) on a base at rest, no torque: the rotor's spin about its fixed axis is conserved
// and the base stays at rest, so its relative rate stays 300 rad/s. Bullet's default (m_maxCoordinateVelocity 100)
// would clip it to 100 on the first step; its default damping (0.04) would slow it.
TEST(SpatialPlant, AFastWheelIsNeitherClippedNorDamped) {
  plant::SpatialDescription d = plant::describeSpatial(spatialScenario());
  d.initial.wheel_rate_radps = {300, 0, 0, 0};
  plant::SpatialPlant p(d);
  for (int k = 0; k < 1000; ++k) p.step();
  const auto st = p.state();
  EXPECT_NEAR(st.wheel_rate_radps[0], 300.0, 1e-9);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(st.base_angular_velocity_W_radps[a], 0.0, 1e-12);
}

// scenarios/spatial/torque_free.yaml as the scenario describes it (system.spatial.initial and .target, converted from
// degrees and roll-pitch-yaw): the plant starts in that state, and over the scenario's 10 s the momentum of chaser and
// tumbling target holds to first order in the step (the scenario's 1 ms against 0.5 ms).
TEST(SpatialPlant, TheTorqueFreeScenarioStartsAsWrittenAndConservesMomentum) {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/torque_free.yaml").scenario;
  const plant::SpatialDescription d = plant::describeSpatial(s);
  {
    const plant::SpatialPlant p(d);
    const auto st = p.state();
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    EXPECT_LT((rotation(st.base.orientation) - R).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(st.base_angular_velocity_W_radps[2], -1.7 * M_PI / 180, 1e-15);
    EXPECT_NEAR(st.wheel_rate_radps[0], 1146 * M_PI / 180, 1e-12);
    EXPECT_NEAR(st.joint_angle_rad[3], 52 * M_PI / 180, 1e-15);
    EXPECT_NEAR(st.joint_rate_radps[6], 11.5 * M_PI / 180, 1e-15);
    ASSERT_TRUE(st.has_target);
    const Eigen::Matrix3d R_T = (Eigen::AngleAxisd(-30 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
    EXPECT_LT((rotation(st.target.orientation) - R_T).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(st.target.position_m[1], 1.6, 1e-15);
    EXPECT_NEAR(st.target_angular_velocity_W_radps[2], 2.5 * M_PI / 180, 1e-15);
  }
  auto drift = [&](double step_s) {
    plant::SpatialDescription dd = d;
    dd.step_s = step_s;
    plant::SpatialPlant p(dd);
    const auto s0 = p.state();
    double worst = 0;
    const long n = std::lround(s.simulation.duration_s / step_s);
    for (long k = 0; k < n; ++k) {
      p.step();
      if ((k + 1) % 500 != 0) continue;
      const auto st = p.state();
      for (int a = 0; a < 3; ++a)
        worst = std::max(worst, std::fabs(st.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]) /
                                    s0.angular_momentum_scale_Nms);
    }
    return worst;
  };
  const double coarse = drift(s.simulation.step_s), fine = drift(s.simulation.step_s / 2);
  EXPECT_NEAR(coarse / fine, 2.0, 0.3) << coarse << " " << fine;
  EXPECT_LT(coarse, 1e-3);  // the scenario's step keeps the drift under 0.1 % of the scale over 10 s
  RecordProperty("rel_drift_angular_10s_dt1e-3", std::to_string(coarse));
}

// The free target: an axisymmetric body (I1 = I2 = 0.4, I3 = 0.9 kg m²) whose tensor is given in a target frame
// turned from its principal axes (so that it has products of inertia: the plant must find the axes), spinning about
// a tilted axis. Torque-free, Euler's equations have the closed form: ω3 (about the symmetry axis) is constant and
// (ω1, ω2) turns at λ = (I3 − I1) / I1 · ω3 in the body. Bullet's first-order integration errs by O(dt): the error
// halves with the step, and at 1 ms it stays under 1 % of |(ω1, ω2)| over 5 s (λT = 6.9 rad: measured 1.7e-3 rad/s of
// 0.36, a phase lag of 5e-3 rad). The target's momentum is conserved with the system's.
TEST(SpatialPlant, AFreeAxisymmetricTargetPrecessesAsEulersEquationsSay) {
  const double I1 = 0.4, I3 = 0.9;
  const Eigen::Matrix3d P = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d I_T = P * Eigen::Vector3d(I1, I1, I3).asDiagonal() * P.transpose();  // in the target frame
  const Eigen::Vector3d w0_body(0.3, -0.2, 1.1);                 // principal axes, rad/s
  auto run = [&](double step_s, double duration_s) {
    plant::SpatialDescription d = moving(spatialScenario());
    d.step_s = step_s;
    plant::SpatialTargetDescription t;
    t.inertia.mass_kg = 20;
    t.inertia.inertia_kgm2 = {I_T(0, 0), I_T(0, 1), I_T(0, 2), I_T(1, 0), I_T(1, 1), I_T(1, 2), I_T(2, 0), I_T(2, 1),
                              I_T(2, 2)};
    t.position_m = {0.5, 2.0, -0.2};
    t.velocity_mps = {0.002, -0.001, 0.003};
    // Target frame = world at t = 0: its principal axes are P's columns, so ω_W = P ω_body.
    const Eigen::Vector3d w0 = P * w0_body;
    t.angular_velocity_W_radps = {w0.x(), w0.y(), w0.z()};
    d.target = t;
    plant::SpatialPlant p(d);
    const auto s0 = p.state();
    const long n = std::lround(duration_s / step_s);
    for (long k = 0; k < n; ++k) p.step();
    return std::pair{s0, p.state()};
  };
  const double T = 5.0;
  const auto [s0, s1] = run(1e-3, T);
  const auto [h0, h1] = run(5e-4, T);
  ASSERT_TRUE(s1.has_target);
  const double lambda = (I3 - I1) / I1 * w0_body.z();
  const Eigen::Vector3d expected(w0_body.x() * std::cos(lambda * T) - w0_body.y() * std::sin(lambda * T),
                                 w0_body.x() * std::sin(lambda * T) + w0_body.y() * std::cos(lambda * T), w0_body.z());
  auto bodyRates = [&](const plant::SpatialPlantState& st) {
    const Eigen::Vector3d w(st.target_angular_velocity_W_radps[0], st.target_angular_velocity_W_radps[1],
                            st.target_angular_velocity_W_radps[2]);
    return Eigen::Vector3d((rotation(st.target.orientation) * P).transpose() * w);  // principal axes
  };
  const double err_coarse = (bodyRates(s1) - expected).norm(), err_fine = (bodyRates(h1) - expected).norm();
  EXPECT_LT(err_coarse, 0.01 * std::hypot(w0_body.x(), w0_body.y()))
      << bodyRates(s1).transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(bodyRates(s1).z(), w0_body.z(), 1e-9);  // the spin about the symmetry axis: constant
  EXPECT_NEAR(err_coarse / err_fine, 2.0, 0.3) << err_coarse << " " << err_fine;
  // The target drifts in a straight line: x = x0 + v t (to the round-off of N additions, ~1e-12 m here).
  EXPECT_NEAR(s1.target.position_m[0], 0.5 + 0.002 * T, 1e-11);
  EXPECT_NEAR(s1.target.position_m[2], -0.2 + 0.003 * T, 1e-11);
  // The system's momentum, the target's included, holds to first order.
  for (int a = 0; a < 3; ++a) {
    const double dc = std::fabs(s1.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]);
    const double df = std::fabs(h1.angular_momentum_Nms[a] - h0.angular_momentum_Nms[a]);
    EXPECT_LT(dc, 1e-4 * s0.angular_momentum_scale_Nms) << a;
    if (dc > 1e-9 * s0.angular_momentum_scale_Nms) {
      EXPECT_NEAR(dc / df, 2.0, 0.4) << a;
    }
  }
}

// The 3-D contact, frictionless and without damping (b_e = 0: a linear spring is perfectly elastic): a target box
// drifting onto the EE tip of the arm at rest, face on, along the EE's +z. Through the impact the force stays along
// the face's normal (no tangential part), and after the separation the kinetic energy is what it was before, up to
// the integration's error, which shrinks with the step (measured: 7.2e-6 of it at 1e-4 s, 2.9e-6 at 5e-5 s; a
// damping sign error would be percents), and the system's momentum is unchanged (a lost reaction on the EE, a fixed
// wall, would keep the energy but not the momentum). 431 steps of contact, 1.37 N at the peak.
namespace {

struct Impact {
  double energy_error = 0;      // |KE after − KE before| / KE before
  double peak_force_N = 0;
  double max_tangential = 0;    // the largest |F × n| / |F| over the contact
  long contact_steps = 0;
  double momentum_change_Ns = 0;  // |P(end) − P(0)|: the contact is internal
};

Impact impact(double step_s) {
  plant::SpatialDescription d = plant::describeSpatial(spatialScenario());
  d.step_s = step_s;
  d.contact = {1e4, 0};
  const auto st0 = plant::SpatialPlant(d).state();
  const Eigen::Matrix3d R_E = rotation(st0.ee.orientation);
  const Eigen::Vector3d z = R_E.col(2), p_E(st0.ee.position_m[0], st0.ee.position_m[1], st0.ee.position_m[2]);
  plant::SpatialTargetDescription t;
  t.inertia = {2.0, {0, 0, 0}, {0.02, 0, 0, 0, 0.02, 0, 0, 0, 0.02}};
  t.size_m = {0.2, 0.2, 0.2};
  const Eigen::Vector3d c = p_E + (0.001 + 0.1) * z, v = -0.01 * z;  // its -z face 1 mm beyond the EE point
  t.position_m = {c.x(), c.y(), c.z()};
  t.orientation = st0.ee.orientation;
  t.velocity_mps = {v.x(), v.y(), v.z()};
  d.target = t;
  plant::SpatialPlant p(d);
  const auto s0 = p.state();
  const double ke0 = s0.kinetic_energy_J;
  Impact r;
  bool touched = false;
  const long n = std::lround(0.5 / step_s);
  for (long k = 0; k < n; ++k) {
    p.step();
    const auto s = p.state();
    if (s.contact_force_N > 0) {
      touched = true;
      ++r.contact_steps;
      r.peak_force_N = std::max(r.peak_force_N, s.contact_force_N);
      const Eigen::Vector3d f(s.contact_force_W_N[0], s.contact_force_W_N[1], s.contact_force_W_N[2]);
      r.max_tangential = std::max(r.max_tangential, f.cross(z).norm() / f.norm());
    } else if (touched) {
      r.energy_error = std::fabs(s.kinetic_energy_J - ke0) / ke0;  // separated: the last value counts
    }
  }
  const auto s1 = p.state();
  r.momentum_change_Ns = std::hypot(s1.momentum_Ns[0] - s0.momentum_Ns[0], s1.momentum_Ns[1] - s0.momentum_Ns[1],
                                    s1.momentum_Ns[2] - s0.momentum_Ns[2]);
  return r;
}

}  // namespace

TEST(SpatialPlant, AFrictionlessElasticImpactKeepsItsEnergyAndItsNormal) {
  const Impact coarse = impact(1e-4), fine = impact(5e-5);
  ASSERT_GT(coarse.contact_steps, 50) << "no contact";
  EXPECT_GT(coarse.peak_force_N, 0.1);
  EXPECT_LT(coarse.max_tangential, 1e-6);
  EXPECT_LT(coarse.energy_error, 1e-4);
  EXPECT_LT(fine.energy_error, coarse.energy_error);
  // The reaction on the EE: the system's momentum does not change, where the target's alone turns by 2 m v0 = 0.04 N s
  // (a fixed wall would conserve the energy too).
  EXPECT_LT(coarse.momentum_change_Ns, 1e-3 * 0.04) << coarse.momentum_change_Ns;
  RecordProperty("energy_error_dt1e-4", std::to_string(coarse.energy_error));
  RecordProperty("peak_force_N", std::to_string(coarse.peak_force_N));
  RecordProperty("contact_steps", std::to_string(coarse.contact_steps));
}

// The gripper in 3-D: the target's fixture at the EE point (its normal along the EE's +z), drifting along the face at
// 1 mm/s; the gripper closes from t = 0 (0.2 s) and holds: the grasp's impulse is internal, so the system's momentum
// holds across it and over a second of holding (measured 4e-8 of the scale). Then the arm is driven (joint torques
// for 1 s) and the target moves with the last link: their relative pose holds (kGraspDrift_*). With the fixture 5 cm
// off, the gripper closes on nothing.
namespace {

plant::SpatialDescription graspCase(double offset_m, double step_s) {
  plant::SpatialDescription d = plant::describeSpatial(spatialScenario());
  d.step_s = step_s;
  const auto st0 = plant::SpatialPlant(d).state();
  const Eigen::Matrix3d R_E = rotation(st0.ee.orientation);
  const Eigen::Vector3d p_E(st0.ee.position_m[0], st0.ee.position_m[1], st0.ee.position_m[2]);
  plant::SpatialTargetDescription t;
  t.inertia = {5.0, {0, 0, 0}, {0.05, 0.01, 0, 0.01, 0.06, 0, 0, 0, 0.04}};
  t.size_m = {0.2, 0.2, 0.2};
  const Eigen::Vector3d c = p_E + 0.1 * R_E.col(2) + offset_m * R_E.col(0), v = 0.001 * R_E.col(1);
  t.position_m = {c.x(), c.y(), c.z()};
  t.orientation = st0.ee.orientation;  // the target's axes the EE's: its -z face towards the tip
  t.velocity_mps = {v.x(), v.y(), v.z()};
  t.fixture_point_m = {0, 0, -0.1};
  t.fixture_normal = {0, 0, 1};
  d.target = t;
  d.gripper = plant::GripperDescription{0.2, 0.01, 0.1745};
  return d;
}

Eigen::Isometry3d transform(const plant::SpatialPose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation(p.orientation);
  T.translation() = Eigen::Vector3d(p.position_m[0], p.position_m[1], p.position_m[2]);
  return T;
}

}  // namespace

TEST(SpatialPlant, TheGripperHoldsTheTargetRigidlyAndMissesAnOffFixture) {
  const double dt = 1e-4;
  plant::SpatialPlant p(graspCase(0.0, dt));
  const auto before = p.state();
  p.setGripperClose(true);
  for (int k = 0; k < 12000; ++k) p.step();  // closed at 0.2 s, then held to 1.2 s
  auto st = p.state();
  ASSERT_EQ(st.gripper_state, 2) << "not holding";
  EXPECT_NEAR(st.grasp_time_s, 0.2, 1e-9);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(st.momentum_Ns[a], before.momentum_Ns[a], 1e-6 * before.momentum_scale_Ns) << a;
    EXPECT_NEAR(st.angular_momentum_Nms[a], before.angular_momentum_Nms[a], 1e-6 * before.angular_momentum_scale_Nms)
        << a;
  }
  const Eigen::Isometry3d rel0 = transform(st.link.back()).inverse() * transform(st.target);
  const auto held = st;
  double worst_p = 0, worst_r = 0;
  for (int k = 0; k < 10000; ++k) {
    const double t = dt * k;
    p.setTorques({0, 0, 0, 0}, {0.3 * std::sin(3 * t), -0.2 * std::cos(2 * t), 0.1, 0.05 * std::sin(5 * t), 0, 0.02, 0});
    p.step();
    if (k % 500 != 499) continue;
    st = p.state();
    const Eigen::Isometry3d rel = transform(st.link.back()).inverse() * transform(st.target);
    worst_p = std::max(worst_p, (rel.translation() - rel0.translation()).norm());
    worst_r = std::max(worst_r, Eigen::AngleAxisd(rel.linear() * rel0.linear().transpose()).angle());
  }
  EXPECT_EQ(st.gripper_state, 2);
  EXPECT_LT(worst_p, kGraspDrift_m);
  EXPECT_LT(worst_r, kGraspDrift_rad);
  // Moved: the torques turned the stack (the test is not of a stack at rest).
  EXPECT_GT((transform(st.target).translation() - transform(held.target).translation()).norm(), 1e-3);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", worst_p);
  RecordProperty("relative_position_drift_m", buf);
  std::snprintf(buf, sizeof buf, "%.3g", worst_r);
  RecordProperty("relative_angle_drift_rad", buf);

  // The grasp's force in the state is the one that moved the target: while held, nothing else acts on it, so each
  // step's m Δv / dt is the grasp force of that step's solve (Newton's second law; measured 3.5e-13 of it, bound 1e-9:
  // the solver's impulse is applied as it is read), while the torques keep the stack turning.
  {
    double worst = 0, largest = 0;
    const double target_mass_kg = graspCase(0.0, dt).target->inertia.mass_kg;
    auto before_step = p.state();
    for (int k = 0; k < 200; ++k) {
      p.setTorques({0, 0, 0, 0}, {0.3, -0.2, 0.1, 0.05, 0, 0.02, 0});
      p.step();
      const auto after = p.state();
      for (int a = 0; a < 3; ++a) {
        const double f = after.grasp_force_W_N[static_cast<std::size_t>(a)];
        const double ma = target_mass_kg * (after.target_velocity_mps[static_cast<std::size_t>(a)] -
                                 before_step.target_velocity_mps[static_cast<std::size_t>(a)]) / dt;
        worst = std::max(worst, std::fabs(f - ma));
        largest = std::max(largest, std::fabs(f));
      }
      before_step = after;
    }
    EXPECT_GT(largest, 1e-3);  // the grasp pulls the target along
    EXPECT_LT(worst, 1e-9 * largest + 1e-12) << worst << " of " << largest;
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", worst / largest);
    RecordProperty("grasp_force_newton_residual", residual);
  }

  plant::SpatialPlant off(graspCase(0.05, dt));
  off.setGripperClose(true);
  for (int k = 0; k < 2500; ++k) off.step();
  EXPECT_EQ(off.state().gripper_state, 3);
}

// Coulomb friction: a box striking the EE tip obliquely (1 cm/s along the EE's z, 10 cm/s across it) slides over the
// tip all through the contact (friction takes μ times the normal impulse, over the target's and the EE's effective
// masses, from the relative sliding: less than its 10 cm/s), so at every instant the tangential force is μ times the
// normal one, against the
// sliding: the impulse on the target, its momentum change, has a tangential part μ times its normal part, pointing
// against the sliding (2 %: the face tilts a little under the off-centre normal force; measured 0.2996 for μ = 0.3).
// Frictionless (μ = 0), the tangential part is only that tilt's (under 1e-3 of the normal part). A slower slide
// (2 cm/s) sticks part-way and gives 0.21: the test's premise is the sliding.
namespace {

struct Glance {
  double normal_Ns = 0, tangential_Ns = 0;  // the target's momentum change along the EE's z and across it
  double against_slide = 0;                 // the tangential change's direction against the initial slide (cos)
  // The wrist F/T's moment (about the EE point) carried to the target's CoM, M_E + (p_E − c_T) × F, summed over the
  // steps it acted in, against the target's angular-momentum change I Δω (an isotropic box: L = I ω in any axes).
  Eigen::Vector3d moment_impulse_Nms = Eigen::Vector3d::Zero(), angular_momentum_change_Nms = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_moment_impulse_Nms = Eigen::Vector3d::Zero();  // the F/T's moment's own part
  double largest_moment_Nm = 0;
};

// `tilt`: the target turned by that angle about the EE's x, so that its face meets the tip obliquely.
Glance glance(double mu, double tilt = 0) {
  plant::SpatialDescription d = plant::describeSpatial(spatialScenario());
  d.step_s = 1e-4;
  d.contact = {1e4, 0};
  d.friction = mu;
  const auto st0 = plant::SpatialPlant(d).state();
  const Eigen::Matrix3d R_E = rotation(st0.ee.orientation);
  const Eigen::Vector3d z = R_E.col(2), x = R_E.col(0);
  const Eigen::Vector3d p_E(st0.ee.position_m[0], st0.ee.position_m[1], st0.ee.position_m[2]);
  plant::SpatialTargetDescription t;
  t.inertia = {2.0, {0, 0, 0}, {0.02, 0, 0, 0, 0.02, 0, 0, 0, 0.02}};
  t.size_m = {0.2, 0.2, 0.2};
  const Eigen::Vector3d c = p_E + (0.001 + 0.1) * z, v = -0.01 * z + 0.1 * x;
  t.position_m = {c.x(), c.y(), c.z()};
  const Eigen::Quaterniond q_T = Eigen::Quaterniond(R_E * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
  t.orientation = {q_T.w(), q_T.x(), q_T.y(), q_T.z()};
  t.velocity_mps = {v.x(), v.y(), v.z()};
  d.target = t;
  plant::SpatialPlant p(d);
  Glance g;
  auto v3 = [](const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  const Eigen::Vector3d w0 = v3(p.state().target_angular_velocity_W_radps);
  for (int k = 0; k < 5000; ++k) {
    const auto s = p.state();  // its force acts over the next step
    if (s.contact_force_N > 0) {
      const Eigen::Vector3d M = v3(s.contact_moment_W_Nm), F = v3(s.contact_force_W_N);
      g.moment_impulse_Nms += d.step_s * (M + (v3(s.ee.position_m) - v3(s.target.position_m)).cross(F));
      g.wrist_moment_impulse_Nms += d.step_s * M;
      g.largest_moment_Nm = std::max(g.largest_moment_Nm, M.norm());
    }
    p.step();
  }
  const auto s1 = p.state();
  g.angular_momentum_change_Nms = 0.02 * (v3(s1.target_angular_velocity_W_radps) - w0);
  const Eigen::Vector3d dp = 2.0 * (Eigen::Vector3d(s1.target_velocity_mps[0], s1.target_velocity_mps[1],
                                                    s1.target_velocity_mps[2]) - v);
  g.normal_Ns = dp.dot(z);
  const Eigen::Vector3d tangential = dp - g.normal_Ns * z;
  g.tangential_Ns = tangential.norm();
  // The target slides along +x over the EE: friction on it points along -x.
  g.against_slide = g.tangential_Ns > 0 ? -tangential.normalized().dot(x) : 0;
  return g;
}

}  // namespace

TEST(SpatialPlant, CoulombFrictionTakesMuOfTheNormalImpulseAgainstTheSliding) {
  const Glance g = glance(0.3);
  ASSERT_GT(g.normal_Ns, 0.02) << "no impact";  // a rebound: about 2 m v_n = 0.04 N s
  EXPECT_NEAR(g.tangential_Ns / g.normal_Ns, 0.3, 0.3 * 0.02) << g.tangential_Ns << " / " << g.normal_Ns;
  EXPECT_GT(g.against_slide, 0.999);
  const Glance none = glance(0.0);
  EXPECT_LT(none.tangential_Ns, 1e-3 * none.normal_Ns);
  RecordProperty("tangential_over_normal", std::to_string(g.tangential_Ns / g.normal_Ns));
}

// The wrist's six-axis F/T (its moment about the EE point, docs/plant.md): a frictionless box whose face is turned by
// 0.3 rad meets the tip sphere off the EE's axis, so the normal force has a lever about the EE point, r_tip (n + z)
// × F; carried to the target's CoM, M_E + (p_E − c_T) × F, and summed over the steps it acted in, it is the angular
// impulse the target took, I Δω, to round-off (measured 5e-16 of it; bound 1e-9: the plant applies exactly that moment
// over each step, and an isotropic box's I ω has no gyroscopic part). The F/T's own part is 9.4 % of it, so a moment
// about another point, or of the wrong sign, fails by far.
TEST(SpatialPlant, TheWristMomentIsTheTargetsAngularImpulseAboutTheEePoint) {
  const Glance g = glance(0.0, 0.3);
  std::printf("largest F/T moment %.3g N m; angular impulse %.4g N m s, the moments' off by %.3g of it, the F/T's "
              "part %.3g of it\n", g.largest_moment_Nm, g.angular_momentum_change_Nms.norm(),
              (g.moment_impulse_Nms - g.angular_momentum_change_Nms).norm() / g.angular_momentum_change_Nms.norm(),
              g.wrist_moment_impulse_Nms.norm() / g.angular_momentum_change_Nms.norm());
  ASSERT_GT(g.normal_Ns, 0.01) << "no impact";
  EXPECT_LT((g.moment_impulse_Nms - g.angular_momentum_change_Nms).norm(), 1e-9 * g.angular_momentum_change_Nms.norm())
      << g.moment_impulse_Nms.transpose() << " vs " << g.angular_momentum_change_Nms.transpose();
  EXPECT_GT(g.wrist_moment_impulse_Nms.norm(), 0.05 * g.angular_momentum_change_Nms.norm());
}

// The contact box is the target's own box (size_m in its axes T), whatever its principal axes: a 0.4 x 0.3 x 0.1 m box
// whose tensor diag(0.3, 0.2, 0.1) puts its principal axes in another order (Eigen sorts the moments), its thin side
// (z, 0.05 m from the CoM) towards the EE, drifting on at 1 cm/s from a 2 mm gap: the first touch is at 0.2 s (to a
// step), not at once (a box turned to its principal axes would reach 0.2 m towards the tip and overlap it).
TEST(SpatialPlant, TheContactBoxIsInTheTargetsOwnAxes) {
  plant::SpatialDescription d = plant::describeSpatial(spatialScenario());
  d.step_s = 1e-4;
  const auto st0 = plant::SpatialPlant(d).state();
  const Eigen::Matrix3d R_E = rotation(st0.ee.orientation);
  const Eigen::Vector3d z = R_E.col(2), p_E(st0.ee.position_m[0], st0.ee.position_m[1], st0.ee.position_m[2]);
  plant::SpatialTargetDescription t;
  t.inertia = {2.0, {0, 0, 0}, {0.3, 0, 0, 0, 0.2, 0, 0, 0, 0.1}};
  t.size_m = {0.4, 0.3, 0.1};
  const Eigen::Vector3d c = p_E + (0.002 + 0.05) * z, v = -0.01 * z;
  t.position_m = {c.x(), c.y(), c.z()};
  t.orientation = st0.ee.orientation;
  t.velocity_mps = {v.x(), v.y(), v.z()};
  d.target = t;
  plant::SpatialPlant p(d);
  double first_touch_s = -1;
  for (int k = 0; k < 3000 && first_touch_s < 0; ++k) {
    p.step();
    if (p.state().contact_force_N > 0) first_touch_s = p.time_s();
  }
  EXPECT_NEAR(first_touch_s, 0.2, 2e-4);
}

// A spatial scenario's gripper reaches the plant with its target; a hand-written description's bad rotations, axes
// and masses are refused naming them.
TEST(SpatialPlant, DescriptionsAreCheckedAndTheScenariosGripperArrives) {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/torque_free.yaml",
                                        {{"system.gripper.enabled=true"}, {"system.gripper.closing_time_s=0.3"}})
                     .scenario;
  const plant::SpatialDescription d = plant::describeSpatial(s);
  ASSERT_TRUE(d.gripper.has_value());
  EXPECT_EQ(d.gripper->closing_time_s, 0.3);
  auto refused = [](plant::SpatialDescription bad, const std::string& what) {
    try {
      plant::SpatialPlant p(bad);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  plant::SpatialDescription a = d;
  a.links[2].joint_rotation_parent = {1, 0, 0, 0, 2, 0, 0, 0, 1};
  refused(a, "link 3's joint rotation is not a rotation");
  plant::SpatialDescription b = d;
  b.links[0].axis = {0, 0, 0};
  refused(b, "link 1's joint axis has no direction");
  plant::SpatialDescription c = d;
  c.wheels[1].mass_kg = -1;
  refused(c, "wheel 2's mass is negative");
  plant::SpatialDescription e = d;
  e.ee_rotation_last = {1, 0, 0, 0, -1, 0, 0, 0, 1};  // a reflection
  refused(e, "the EE's rotation is not a rotation");
}

// The direct multibody step (engine/plant/src/direct_step.hpp, the default) and Bullet's world give the same numbers
// bit for bit: the grasp case (the target drifting onto the EE, the contact, the close command, the grasp, after which
// both step through the world) with the joints driven, every state compared at every step for 0.5 s.
TEST(SpatialPlant, TheDirectStepIsTheWorldsStepBitForBit) {
  const double dt = 1e-4;
  plant::SpatialPlant direct(graspCase(0.0, dt)), world(graspCase(0.0, dt), plant::PlantOptions{.step_through_world = true});
  direct.setGripperClose(true);
  world.setGripperClose(true);
  ASSERT_TRUE(direct.stepsDirectly());  // the comparison is of the two paths, not of the world with itself
  ASSERT_FALSE(world.stepsDirectly());
  auto same = [](const plant::SpatialPlantState& a, const plant::SpatialPlantState& b) {
    return a.base.position_m == b.base.position_m && a.base.orientation == b.base.orientation &&
           a.base_velocity_mps == b.base_velocity_mps && a.base_angular_velocity_W_radps == b.base_angular_velocity_W_radps &&
           a.wheel_rate_radps == b.wheel_rate_radps && a.joint_angle_rad == b.joint_angle_rad &&
           a.joint_rate_radps == b.joint_rate_radps && a.target.position_m == b.target.position_m &&
           a.target.orientation == b.target.orientation && a.contact_force_N == b.contact_force_N &&
           a.gripper_state == b.gripper_state;
  };
  bool touched = false;
  for (int k = 0; k < 5000; ++k) {
    const double t = dt * k;
    const std::vector<double> wheels{0.01, 0, -0.01, 0}, joints{0.3 * std::sin(3 * t), -0.2, 0.1, 0, 0, 0.02, 0};
    direct.setTorques(wheels, joints);
    world.setTorques(wheels, joints);
    direct.step();
    world.step();
    const auto a = direct.state(), b = world.state();
    touched = touched || a.contact_force_N > 0;
    ASSERT_TRUE(same(a, b)) << "step " << k;
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(direct.state().gripper_state, 2);  // held: the comparison covers the grasp and holding through the world
  EXPECT_FALSE(direct.stepsDirectly());        // which the held plant steps through
}
