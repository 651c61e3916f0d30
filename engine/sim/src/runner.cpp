#include "ccsim/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "ccsim/control/controller.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/sensors/sensors.hpp"
#include "ccsim/sim/frame_sink.hpp"
#include "ccsim/sim/json.hpp"
#include "ccsim/sim/output_dir.hpp"
#include "ccsim/sim/progress.hpp"
#include "ccsim/sim/telemetry.hpp"
#include "ccsim/version.hpp"

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<std::string> telemetryColumns(const scenario::Scenario& s) {
  std::vector<std::string> c = {"t_s",      "base_x_m", "base_y_m",      "base_angle_deg", "attitude_error_deg",
                                "base_rate_dps", "ee_x_m", "ee_y_m", "ee_angle_deg"};
  const std::size_t n = s.system.arm.links.size();
  for (std::size_t j = 1; j <= n; ++j) c.push_back("q" + std::to_string(j) + "_deg");
  for (std::size_t j = 1; j <= n; ++j) c.push_back("q" + std::to_string(j) + "_desired_deg");
  for (std::size_t j = 1; j <= n; ++j) c.push_back("tau" + std::to_string(j) + "_Nm");
  for (std::size_t w = 1; w <= s.system.wheels.size(); ++w) {
    c.push_back("tau_rw" + std::to_string(w) + "_Nm");
    c.push_back("wheel" + std::to_string(w) + "_rate_radps");
  }
  for (const char* k : {"target_x_m", "target_y_m", "target_angle_deg", "contact_force_N", "momentum_x_Ns",
                        "momentum_y_Ns", "angular_momentum_z_Nms"})
    c.push_back(k);
  return c;
}

// Running maxima for summary.json.
struct Metrics {
  bool have_initial = false;
  double p0x = 0, p0y = 0, l0 = 0;
  double max_scale_p = 0, max_scale_l = 0, max_dp = 0, max_dl = 0;
  double max_attitude_error_deg = 0;
  double max_joint_error_deg = 0;

  void observe(const plant::PlantState& st, double attitude_error_deg) {
    if (!have_initial) {
      p0x = st.momentum_Ns[0];
      p0y = st.momentum_Ns[1];
      l0 = st.angular_momentum_z_Nms;
      have_initial = true;
    }
    max_scale_p = std::max(max_scale_p, st.momentum_scale_Ns);
    max_scale_l = std::max(max_scale_l, st.angular_momentum_scale_Nms);
    max_dp = std::max(max_dp, std::hypot(st.momentum_Ns[0] - p0x, st.momentum_Ns[1] - p0y));
    max_dl = std::max(max_dl, std::fabs(st.angular_momentum_z_Nms - l0));
    max_attitude_error_deg = std::max(max_attitude_error_deg, std::fabs(attitude_error_deg));
  }
  double relDrift() const {
    const double rp = max_scale_p > 0 ? max_dp / max_scale_p : 0;
    const double rl = max_scale_l > 0 ? max_dl / max_scale_l : 0;
    return std::max(rp, rl);
  }
};

std::string phaseText(double t, const scenario::Trajectory& tr) {
  if (t < tr.start_s) return "waiting";
  if (t < tr.start_s + tr.duration_s) return "free-space motion";
  return "holding";
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

fs::path dataDir() {
  if (const char* env = std::getenv("CCSIM_DATA_DIR"); env != nullptr && *env != '\0') return fs::path(env);
  return fs::path(kSourceDir);
}

RunResult runScenario(const scenario::LoadedScenario& loaded, const RunOptions& opt) {
  const scenario::Scenario& s = loaded.scenario;
  const auto wall_start = std::chrono::steady_clock::now();

  // Everything that can fail at start-up fails before any output exists.
  if (fs::exists(opt.out_dir) && !opt.force)
    throw OutputDirError("output directory " + opt.out_dir.string() + " already exists (use --force to replace it)");
  plant::Plant plant(s);
  sensors::Sensors sensors(s);
  auto controller = control::makeController(s);
  const bool rendering = opt.render && s.render.enabled;
  const auto columns = telemetryColumns(s);
  FrameSink frames(s, columns, dataDir(), rendering);
  StagedOutputDir out(opt.out_dir, opt.force);
  frames.open(out.staging());
  writeText(out.staging() / "scenario.yaml",
            "# Effective scenario of this run (extends, --set overrides and defaults applied).\n"
            "# Source: " + s.source_path + "\n" + scenario::emitYaml(loaded.effective));

  const double dt = s.simulation.step_s;
  const long n_steps = std::lround(s.simulation.duration_s / dt);
  const long ctrl_every = std::lround(1.0 / (s.controller.manipulator_rate_hz * dt));
  const long sc_every = std::lround(1.0 / (s.controller.spacecraft_rate_hz * dt));
  const long n_frames = static_cast<long>(std::floor(s.simulation.duration_s * s.render.fps + 1e-9));

  CsvWriter csv((out.staging() / "telemetry.csv").string(), columns);
  std::vector<double> row(csv.columns());
  ports::SensorReadings readings;
  ports::ActuatorCommand command;
  Metrics metrics;
  Progress progress(s.simulation.duration_s, opt.quiet);
  const std::string law = controller->name();
  const std::size_t n_joints = s.system.arm.links.size();
  const double attitude_ref = s.system.base.angle_rad;

  long next_frame = 0;
  auto info = [&](double t) { return FrameInfo{law, phaseText(t, s.trajectory)}; };
  if (n_frames > 0) frames.frame(next_frame++, plant.state(), info(0.0));
  plant::PlantState previous;
  long tick = 0;
  for (long k = 0; k < n_steps; ++k) {
    const plant::PlantState& st = plant.state();
    const double attitude_error_deg = std::remainder(st.base.angle_rad - attitude_ref, 2 * M_PI) * kRadToDeg;
    if (k % ctrl_every == 0) {
      sensors.sample(st, readings);
      controller->update(readings, k % sc_every == 0, command);
      plant.setCommand(command);
      if (tick++ % s.outputs.telemetry_every_ticks == 0) {
        std::size_t c = 0;
        const auto& targets = controller->targets();
        for (double v : {st.t_s, st.base.position_m[0], st.base.position_m[1], st.base.angle_rad * kRadToDeg,
                         attitude_error_deg, st.base_rate_radps * kRadToDeg, st.ee.position_m[0],
                         st.ee.position_m[1], st.ee.angle_rad * kRadToDeg})
          row[c++] = v;
        for (std::size_t j = 0; j < n_joints; ++j) row[c++] = st.joint_angle_rad[j] * kRadToDeg;
        for (std::size_t j = 0; j < n_joints; ++j) row[c++] = targets.joint_angle_rad[j] * kRadToDeg;
        for (std::size_t j = 0; j < n_joints; ++j) row[c++] = command.joint_torque_Nm[j];
        for (std::size_t w = 0; w < command.wheel_torque_Nm.size(); ++w) {
          row[c++] = command.wheel_torque_Nm[w];
          row[c++] = st.wheel_rate_radps[w];
        }
        for (double v : {st.target.position_m[0], st.target.position_m[1], st.target.angle_rad * kRadToDeg,
                         st.contact_force_N, st.momentum_Ns[0], st.momentum_Ns[1], st.angular_momentum_z_Nms})
          row[c++] = v;
        csv.row(row);
        frames.record(row);
      }
      for (std::size_t j = 0; j < n_joints; ++j)
        metrics.max_joint_error_deg = std::max(
            metrics.max_joint_error_deg,
            std::fabs(st.joint_angle_rad[j] - controller->targets().joint_angle_rad[j]) * kRadToDeg);
    }
    metrics.observe(st, attitude_error_deg);
    if (next_frame < n_frames) previous = st;
    plant.step();
    progress.update(plant.time_s());
    // Frames whose time falls in (t_prev, t_now]: the state at exactly j / fps.
    while (next_frame < n_frames) {
      const double t_frame = static_cast<double>(next_frame) / s.render.fps;
      const double t_now = plant.time_s();
      if (t_frame > t_now + 1e-12) break;
      const double alpha = (t_frame - previous.t_s) / (t_now - previous.t_s);
      frames.frame(next_frame++, interpolate(previous, plant.state(), std::clamp(alpha, 0.0, 1.0)), info(t_frame));
    }
  }
  const plant::PlantState& final_state = plant.state();
  metrics.observe(final_state, std::remainder(final_state.base.angle_rad - attitude_ref, 2 * M_PI) * kRadToDeg);
  progress.finish();
  csv.close();
  frames.finish();

  double final_joint_error_deg = 0;
  for (std::size_t j = 0; j < n_joints; ++j)
    final_joint_error_deg = std::max(final_joint_error_deg,
                                     std::fabs(std::remainder(final_state.joint_angle_rad[j] -
                                                                  s.trajectory.joint_goal_rad[j], 2 * M_PI)) *
                                         kRadToDeg);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  JsonObject summary;
  summary.set("scenario.name", s.name);
  summary.set("controller.law", law);
  summary.set("timing.sim_duration_s", static_cast<double>(n_steps) * dt);
  summary.set("timing.steps", n_steps);
  summary.set("timing.wall_s", wall_s);
  summary.set("timing.real_time_factor", wall_s > 0 ? static_cast<double>(n_steps) * dt / wall_s : 0.0);
  summary.set("momentum.max_rel_drift", metrics.relDrift());
  summary.set("momentum.max_linear_drift_Ns", metrics.max_dp);
  summary.set("momentum.max_angular_drift_Nms", metrics.max_dl);
  summary.set("attitude.max_error_deg", metrics.max_attitude_error_deg);
  summary.set("joints.max_tracking_error_deg", metrics.max_joint_error_deg);
  summary.set("joints.final_error_deg", final_joint_error_deg);
  summary.set("render.frames", rendering ? next_frame : 0L);
  summary.set("render.video", rendering && s.outputs.video);
  writeText(out.staging() / "summary.json", summary.dump());
  out.commit();
  return RunResult{out.final(), n_steps, rendering ? next_frame : 0L, wall_s};
}

}  // namespace ccsim::sim
