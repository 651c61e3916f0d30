#pragma once
// Systems and states shared by the model tests: the paper's Table I system (from the scenario files) and
// spatial arms on a base with four wheels in a pyramid, built here; seeded random states; motion along a
// constant generalized velocity (v̇_q = 0), which finite differences use as "along the motion".
#include <Eigen/Geometry>
#include <cstdio>
#include <random>
#include <string>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/load.hpp"

namespace ccsim::model::test {

inline Description tableOne() {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml");
  return describe(s.scenario.system);
}

inline scenario::System tableOneSystem() {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml")
      .scenario.system;
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng, double scale = 3.0) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d r(u(rng), u(rng), u(rng));
  return Eigen::AngleAxisd(scale * u(rng), r.normalized()).toRotationMatrix();
}

inline Eigen::Matrix3d randomInertia(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const Eigen::Matrix3d R = randomRotation(rng);
  const Eigen::Vector3d d(u(rng), u(rng), u(rng));
  return scale * R * d.asDiagonal() * R.transpose();
}

// A 100 kg base with four wheels in a pyramid (spin axes 54.74° from +z, 90° apart in azimuth, off the base
// CoM) and an n-joint arm with generic (non-orthogonal) joint frames, offsets and full inertia tensors.
inline Description spatialArm(int n_joints, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Description d;
  d.dimension = Dimension::Spatial;
  d.base.mass_kg = 100;
  d.base.inertia_kgm2 = randomInertia(rng, 10.0);
  const double beta = std::acos(1 / std::sqrt(3.0));
  for (int k = 0; k < 4; ++k) {
    const double az = M_PI / 4 + k * M_PI / 2;
    WheelDescription w;
    w.axis_B = Eigen::Vector3d(std::sin(beta) * std::cos(az), std::sin(beta) * std::sin(az), std::cos(beta));
    w.position_B = Eigen::Vector3d(0.3 * std::cos(az), 0.3 * std::sin(az), -0.2);
    w.mass_kg = 1.0;
    w.spin_inertia_kgm2 = 0.02;
    w.transverse_inertia_kgm2 = 0.011;
    d.wheels.push_back(w);
  }
  for (int i = 0; i < n_joints; ++i) {
    LinkDescription l;
    l.joint_position_parent_m = i == 0 ? Eigen::Vector3d(0.1, 0.05, 0.6) : Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.3);
    l.joint_rotation_parent = i == 0 ? Eigen::Matrix3d::Identity() : randomRotation(rng, 0.6);
    // Alternate roughly z / y axes so that the arm Jacobian is full rank, then tilt them a little.
    const Eigen::Vector3d a = (i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY()) +
                              0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    l.axis = a.normalized();
    l.inertia.mass_kg = 2.0 + u(rng);
    l.inertia.com_m = Eigen::Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.15);
    l.inertia.inertia_kgm2 = randomInertia(rng, 0.05);
    d.links.push_back(l);
  }
  d.ee_position_last_m = Eigen::Vector3d(0.01, -0.02, 0.25);
  d.ee_rotation_last = randomRotation(rng, 0.5);
  return d;
}

// A random state of the model's dimension: planar states stay planar.
inline State randomState(const Model& m, std::mt19937& rng, double rate_scale = 1.0) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto vec = [&](int n, double s) {
    Eigen::VectorXd v(n);
    for (int k = 0; k < n; ++k) v(k) = s * u(rng);
    return v;
  };
  const int nr = m.nWheels(), nm = m.nJoints();
  if (m.dimension() == Dimension::Planar) {
    return State::planar(u(rng), u(rng), 3 * u(rng), 0.2 * rate_scale * u(rng), 0.2 * rate_scale * u(rng),
                         0.5 * rate_scale * u(rng), vec(nr, 3), vec(nr, 5 * rate_scale), vec(nm, 1.5),
                         vec(nm, rate_scale));
  }
  State s;
  s.p_WB = vec(3, 1);
  s.q_WB = Eigen::Quaterniond(randomRotation(rng));
  s.v_WB = vec(3, 0.2 * rate_scale);
  s.omega_W = vec(3, 0.5 * rate_scale);
  s.q_rw = vec(nr, 3);
  s.qd_rw = vec(nr, 5 * rate_scale);
  s.q = vec(nm, 1.5);
  s.qd = vec(nm, rate_scale);
  return s;
}

// The state reached after time t along the constant generalized velocity v_q (v̇_q = 0): the base CoM moves
// with v_b, the base turns at the constant ω_b (in W), wheel and joint angles move at their rates.
inline State advance(const Model& m, const State& s, const Eigen::VectorXd& v_q, double t) {
  State r = s;
  r.setVelocity(m, v_q);
  r.p_WB = s.p_WB + t * r.v_WB;
  const Eigen::Vector3d phi = t * r.omega_W;
  const double a = phi.norm();
  const Eigen::Quaterniond dq = a > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, phi / a)) : Eigen::Quaterniond::Identity();
  r.q_WB = (dq * s.q_WB).normalized();
  r.q_rw = s.q_rw + t * r.qd_rw;
  r.q = s.q + t * r.qd;
  return r;
}

// Rotation vector of R (log map).
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// For RecordProperty: std::to_string prints 0.000000 for small errors.
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

inline double relErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return scale == 0 ? 0 : (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace ccsim::model::test
