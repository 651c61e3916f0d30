// buildScenario's checks across sections: what a key must agree with in another section (the arm's links, the plant
// step, the run's frames), made once every section is built. The checks within one section stay in its builder.
#include <algorithm>
#include <cmath>

#include "build_common.hpp"

namespace ccsim::scenario::build {
namespace {

// The control periods must be whole numbers of plant steps, so the loops stay in phase.
void checkRate(const Node& controller, const std::string& key, double step_s, Errors& errors) {
  const double rate = number(controller, key);
  const double steps = 1.0 / (rate * step_s);
  if (steps < 1.0 - 1e-9 || std::fabs(steps - std::round(steps)) > 1e-6 * steps)
    errors.push_back(diagnostic(at(controller, key).origin, "controller." + key,
                                "the control period (1 / rate) must be a whole number of simulation.step_s steps; "
                                "1 / (" + at(controller, key).scalar + " Hz * step) = " + std::to_string(steps)));
}

void checkController(const Node& root, const Scenario& s, Errors& errors) {
  const Node& ctl = at(root, "controller");
  if (s.controller.law == "none" && s.system.dimension == "planar")
    errors.push_back(diagnostic(at(ctl, "law").origin, "controller.law",
                                "none (the actuators off) runs spatial systems only so far"));
  if (s.controller.law != "joint_pd" && s.controller.law != "none" && s.system.dimension == "planar") {
    // The task laws control [θ_b, x_e, y_e, θ_e] with [τ_rw, τ]: at least three joints for the EE rows and one
    // actuator more for the attitude (eq. 51 needs as many actuators as controlled coordinates).
    const std::size_t nj = s.system.arm.links.size(), nw = s.system.wheels.size();
    if (nj < 3 || nw + nj < 4)
      errors.push_back(diagnostic(at(ctl, "law").origin, "controller.law",
                                  s.controller.law + " controls the attitude and the EE pose (4 coordinates) and needs "
                                  "at least 3 joints and 4 actuators; the system has " + std::to_string(nj) +
                                  " joint(s) and " + std::to_string(nw) + " wheel(s)"));
  }
  if (s.controller.estimator.type == "kalman" && s.system.dimension == "planar" && s.system.arm.links.size() != 3)
    errors.push_back(diagnostic(at(at(ctl, "estimator"), "type").origin, "controller.estimator.type",
                                "kalman needs as many joints as planar task coordinates (3), got " +
                                    std::to_string(s.system.arm.links.size())));
  const Node& cap = at(ctl, "capture");
  if (cap.find("hold_joint_angles_deg") != nullptr)
    onePerLink(s, cap, "hold_joint_angles_deg", "controller.capture.hold_joint_angles_deg",
               s.controller.capture.hold_joint_angles_rad.size(), errors);
  const bool spatial_task_law = s.system.dimension == "spatial" &&
                                (s.controller.law == "mbpd" || s.controller.law == "impedance" || s.controller.law == "ccc");
  // A chaser from a URDF that could not be read has no links: its own errors say why, not this check.
  const Node* urdf = root.find("system") ? root.find("system")->find("spatial") : nullptr;
  urdf = urdf ? urdf->find("urdf") : nullptr;
  const bool urdf_failed = urdf && urdf->find("file") && s.system.spatial.links.empty();
  if (spatial_task_law && !urdf_failed) {
    // The spatial task laws control [θ_b, r_e, θ_e] (9 coordinates) with [τ_rw, τ]: at least 6 joints for the EE's
    // 6-D pose and 9 actuators (eq. 51), and the path's end (no target point to take it from yet).
    const std::size_t nj = s.system.spatial.links.size(), nw = s.system.spatial.wheels.size();
    if (nj < 6 || nw + nj < 9)
      errors.push_back(diagnostic(at(ctl, "law").origin, "controller.law",
                                  s.controller.law + " on a spatial system controls the attitude and the EE's 6-D pose "
                                  "(9 coordinates) and needs at least 6 joints and 9 actuators; the system has " +
                                      std::to_string(nj) + " joint(s) and " + std::to_string(nw) + " wheel(s)"));
    if (!s.trajectory.has_ee_goal_xyz)
      errors.push_back(diagnostic(at(root, "trajectory").origin, "trajectory.ee_goal_xyz_m",
                                  "missing required key (a spatial " + s.controller.law + " needs the EE's goal point)"));
  }
  checkRate(ctl, "manipulator_rate_hz", s.simulation.step_s, errors);
  checkRate(ctl, "spacecraft_rate_hz", s.simulation.step_s, errors);
  if (s.controller.spacecraft_rate_hz > s.controller.manipulator_rate_hz) {
    errors.push_back(diagnostic(at(ctl, "spacecraft_rate_hz").origin, "controller.spacecraft_rate_hz",
                                "must not exceed controller.manipulator_rate_hz"));
  } else {
    // The spacecraft loop runs on manipulator ticks (every n-th): its period must be a whole number of them, or its
    // ticks come at the common multiple of the two periods while the gyro integrates over its own.
    const double ticks = s.controller.manipulator_rate_hz / s.controller.spacecraft_rate_hz;
    if (std::fabs(ticks - std::round(ticks)) > 1e-6 * ticks)
      errors.push_back(diagnostic(at(ctl, "spacecraft_rate_hz").origin, "controller.spacecraft_rate_hz",
                                  "the spacecraft period must be a whole number of manipulator periods; "
                                  "manipulator_rate_hz / spacecraft_rate_hz = " + std::to_string(ticks)));
  }
}

// Whether the wheels' unit axes span three directions: the smallest eigenvalue of G = Σ a aᵀ (symmetric, positive
// semi-definite; its eigenvalues in closed form, the trigonometric solution of the characteristic cubic) is at least
// 1e-9 of G's Frobenius norm.
bool wheelsSpanThreeDirections(const std::vector<SpatialWheel>& wheels) {
  double G[3][3] = {};
  for (const auto& w : wheels) {
    const double norm2 = w.axis[0] * w.axis[0] + w.axis[1] * w.axis[1] + w.axis[2] * w.axis[2];
    if (!(norm2 > 0)) continue;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) G[i][j] += w.axis[i] * w.axis[j] / norm2;
  }
  double frob = 0;
  for (const auto& row : G)
    for (double v : row) frob += v * v;
  frob = std::sqrt(frob);
  if (!(frob > 0)) return false;
  const double p1 = G[0][1] * G[0][1] + G[0][2] * G[0][2] + G[1][2] * G[1][2];
  const double q = (G[0][0] + G[1][1] + G[2][2]) / 3;
  const double p2 = (G[0][0] - q) * (G[0][0] - q) + (G[1][1] - q) * (G[1][1] - q) + (G[2][2] - q) * (G[2][2] - q) + 2 * p1;
  const double p = std::sqrt(p2 / 6);
  double lambda_min = q;
  if (p > 0) {
    double B[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) B[i][j] = (G[i][j] - (i == j ? q : 0)) / p;
    const double det = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                       B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
    const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
    lambda_min = q + 2 * p * std::cos(phi + 2 * M_PI / 3);  // the smallest of q + 2p cos(φ + 2πk/3)
  }
  return lambda_min >= 1e-9 * frob;
}

void checkTrajectory(const Node& root, const Scenario& s, Errors& errors) {
  const Node& traj = at(root, "trajectory");
  if (s.system.dimension == "spatial") {  // the goal of a spatial joint_pd, one angle a joint of system.spatial
    const std::size_t n = s.system.spatial.links.size(), got = s.trajectory.joint_goal_rad.size();
    if (s.controller.law != "joint_pd") return;  // not read by a spatial system's other laws
    // Its wheels hold the attitude about every axis: their axes must span three directions. The same test as the
    // law's (spatial_joint_pd.cpp): G = Σ a aᵀ of the unit axes, its smallest eigenvalue against 1e-9 of its norm.
    // Not made on a system that already has errors (a URDF that failed has no wheels yet).
    if (errors.empty() && !wheelsSpanThreeDirections(s.system.spatial.wheels)) {
      const std::size_t n_wheels = s.system.spatial.wheels.size();
      errors.push_back(diagnostic(at(at(root, "controller"), "law").origin, "controller.law",
                                  "joint_pd on a spatial system holds the attitude with its wheels, whose axes must span "
                                  "three directions (system.spatial.wheels: " + std::to_string(n_wheels) +
                                      (n_wheels == 1 ? " wheel does not)" : " wheels do not)")));
    }
    if (traj.find("joint_goal_deg") == nullptr)
      errors.push_back(diagnostic(traj.origin, "trajectory.joint_goal_deg", "missing required key (joint_pd needs it)"));
    else if (got != n)
      errors.push_back(diagnostic(at(traj, "joint_goal_deg").origin, "trajectory.joint_goal_deg",
                                  "expected one angle per joint of system.spatial (" + std::to_string(n) + "), got " +
                                      std::to_string(got)));
    return;
  }
  if (traj.find("joint_goal_deg") != nullptr)
    onePerLink(s, traj, "joint_goal_deg", "trajectory.joint_goal_deg", s.trajectory.joint_goal_rad.size(), errors);
  else if (s.controller.law == "joint_pd")
    errors.push_back(diagnostic(traj.origin, "trajectory.joint_goal_deg", "missing required key (joint_pd needs it)"));
}

// A snapshot past the last frame would not be written: the last frame is at floor(duration fps) - 1.
void checkSnapshots(const Node& root, const Scenario& s, Errors& errors) {
  const Node& out = at(root, "outputs");
  for (std::size_t i = 0; i < s.outputs.snapshot_times_s.size(); ++i) {
    const double last_frame_s = (std::floor(s.simulation.duration_s * s.render.fps + 1e-9) - 1) / s.render.fps;
    if (std::lround(s.outputs.snapshot_times_s[i] * s.render.fps) > std::lround(last_frame_s * s.render.fps)) {
      errors.push_back(diagnostic(at(out, "snapshot_times_s").origin, "outputs.snapshot_times_s." + std::to_string(i),
                                  "a snapshot's time is past the run's last frame, t = " + std::to_string(last_frame_s) +
                                      " s (frame floor(duration fps) - 1)"));
      break;
    }
  }
}

}  // namespace

void onePerLink(const Scenario& s, const Node& parent, const std::string& key, const std::string& path, std::size_t got,
                Errors& errors) {
  const std::size_t n_links = s.system.arm.links.size();
  if (got != n_links)
    errors.push_back(diagnostic(at(parent, key).origin, path, "expected one angle per link (" +
                                                                  std::to_string(n_links) + "), got " +
                                                                  std::to_string(got)));
}

void checkAcrossSections(const Node& root, const Scenario& s, Errors& errors) {
  checkController(root, s, errors);
  checkTrajectory(root, s, errors);
  checkSnapshots(root, s, errors);
}

}  // namespace ccsim::scenario::build
