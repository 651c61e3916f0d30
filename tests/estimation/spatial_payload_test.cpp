// The spatial estimator carries a held target (model::withSpatialPayload from the first tick the fingers hold): on a
// chaser whose arm holds contact_ccc's 16.7 kg target and is driven by constant joint torques (the truth integrated
// here from the merged model's forward dynamics at 0.1 ms, the controller's own model as the plant), read through
// Table III's 500-count encoders (0.003 rad) and noisy rates, the joint rates it estimates are much closer to the truth
// when the readings say "holding" (the payload in its model) than when they do not (the bare arm's accelerations,
// wrong by the target's inertia): measured 6.8e-4 against 0.111 rad/s rms over 0.5–2 s; bound: half the bare one's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ccsim/estimation/spatial_estimator.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/payload.hpp"
#include "ccsim/scenario/load.hpp"

namespace ccsim::estimation {
namespace {

// The rms of the joint-rate estimate's error over 0.5–2 s, the readings' gripper_holding as given.
double jointRateError(bool holding_reported) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/contact_ccc.yaml",
                             {{"conditions.ideal=false"}, {"sensors.noise=true"}, {"controller.estimator.type=kalman"},
                              {"sensors.encoder_resolution_rad=0.003"}})
          .scenario;
  const scenario::System believed = model::believedSystem(s);
  const model::Model bare = model::Model::build(model::describe(believed));
  model::State st;
  st.q_rw.setZero(bare.nWheels());
  st.qd_rw.setZero(bare.nWheels());
  st.q = Eigen::Map<const Eigen::VectorXd>(s.system.spatial.initial.joint_angles_rad.data(), bare.nJoints());
  st.qd.setZero(bare.nJoints());
  model::Data d0(bare);
  model::forwardKinematics(bare, d0, st);
  // The target held where the scenario puts it, rigidly on the last link.
  const auto& t = believed.spatial.target;
  const Eigen::Matrix3d R_T = model::rotationZyx(Eigen::Vector3d(t.rpy_rad[0], t.rpy_rad[1], t.rpy_rad[2]));
  Eigen::Matrix3d I_T;
  I_T << t.inertia_kgm2[0], t.inertia_kgm2[3], t.inertia_kgm2[4], t.inertia_kgm2[3], t.inertia_kgm2[1],
      t.inertia_kgm2[5], t.inertia_kgm2[4], t.inertia_kgm2[5], t.inertia_kgm2[2];
  const Eigen::Vector3d p_T(t.position_m[0], t.position_m[1], t.position_m[2]);
  const model::Model truth = model::Model::build(model::withSpatialPayload(bare, d0, p_T, R_T, t.mass_kg, I_T));
  model::Data d(truth);
  const int nj = truth.nJoints(), nw = truth.nWheels();
  Eigen::VectorXd tau(nj), tau_rw = Eigen::VectorXd::Zero(nw);
  tau << 0.5, -0.3, 0.2, 0.1, 0.05, 0.02, 0.01;

  const auto est = makeSpatialEstimator(s);
  ports::ActuatorCommand applied;
  applied.wheel_torque_Nm.assign(static_cast<std::size_t>(nw), 0.0);
  applied.joint_torque_Nm.assign(tau.data(), tau.data() + nj);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double q = s.sensors.encoder_resolution_rad, dT = s.sensors.velocity_difference_period_s;
  const double s_rate = std::sqrt(2.0 / (dT * dT) * q * q / 12);
  const double T = 1.0 / s.controller.manipulator_rate_hz, h = 1e-4;
  const long sub = std::lround(T / h);
  ports::SpatialSensorReadings in, out;
  double err = 0;
  long n = 0;
  for (long k = 0; static_cast<double>(k) * T < 2.0; ++k) {
    if (k > 0) {
      for (long i = 0; i < sub; ++i) {  // semi-implicit Euler of the merged model
        model::computeDynamics(truth, d, st);
        const Eigen::VectorXd a = model::forwardDynamics(truth, d, st, tau_rw, tau, Eigen::VectorXd());
        Eigen::VectorXd v = st.velocity(truth) + h * a;
        st.setVelocity(truth, v);
        st.p_WB += h * st.v_WB;
        const Eigen::Vector3d phi = h * st.omega_W;
        if (phi.norm() > 0) st.q_WB = (Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * st.q_WB).normalized();
        st.q_rw += h * st.qd_rw;
        st.q += h * st.qd;
      }
    }
    in.t_s = static_cast<double>(k) * T;
    const Eigen::Matrix3d R = st.q_WB.toRotationMatrix();
    const Eigen::Vector3d w_B = R.transpose() * st.omega_W;
    for (int a = 0; a < 3; ++a) {
      in.base_position_m[static_cast<std::size_t>(a)] = st.p_WB(a) + s.sensors.camera_position_sigma_m * n01(rng);
      in.base_velocity_mps[static_cast<std::size_t>(a)] =
          st.v_WB(a) + std::sqrt(2.0) / dT * s.sensors.camera_position_sigma_m * n01(rng);
      in.base_rate_B_radps[static_cast<std::size_t>(a)] = w_B(a);
    }
    in.base_orientation = {st.q_WB.w(), st.q_WB.x(), st.q_WB.y(), st.q_WB.z()};
    in.wheel_rate_radps.resize(static_cast<std::size_t>(nw));
    for (int w = 0; w < nw; ++w) in.wheel_rate_radps[static_cast<std::size_t>(w)] = st.qd_rw(w) + s_rate * n01(rng);
    in.joint_angle_rad.resize(static_cast<std::size_t>(nj));
    in.joint_rate_radps.resize(static_cast<std::size_t>(nj));
    for (int j = 0; j < nj; ++j) {
      in.joint_angle_rad[static_cast<std::size_t>(j)] = q * std::round(st.q(j) / q);
      in.joint_rate_radps[static_cast<std::size_t>(j)] = st.qd(j) + s_rate * n01(rng);
    }
    in.has_target = true;
    in.target_position_m = {p_T.x(), p_T.y(), p_T.z()};  // not moved far in 2 s; the payload's pose is taken once
    const Eigen::Quaterniond qT(R_T);
    in.target_orientation = {qT.w(), qT.x(), qT.y(), qT.z()};
    in.gripper_holding = holding_reported;
    in.gripper_closure = holding_reported ? 1.0 : 0.0;
    est->update(in, applied, out);
    if (in.t_s < 0.5) continue;
    for (int j = 0; j < nj; ++j) {
      const double e = out.joint_rate_radps[static_cast<std::size_t>(j)] - st.qd(j);
      err += e * e;
      ++n;
    }
  }
  return std::sqrt(err / static_cast<double>(n));
}

TEST(SpatialEstimatorPayload, AHeldTargetIsCarriedInTheModel) {
  const double held = jointRateError(true), bare = jointRateError(false);
  std::printf("joint-rate rms error: %.3g rad/s with the payload, %.3g without\n", held, bare);
  EXPECT_LT(held, 0.5 * bare);
}

}  // namespace
}  // namespace ccsim::estimation
