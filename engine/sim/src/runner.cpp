#include "ccsim/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>

#include "actuator_telemetry.hpp"
#include "ccsim/control/controller.hpp"
#include "ccsim/control/supervisor.hpp"
#include "ccsim/estimation/estimator.hpp"
#include "ccsim/log/run_log.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/sensors/sensors.hpp"
#include "ccsim/sim/frame_sink.hpp"
#include "ccsim/sim/summary_json.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/sim/progress.hpp"
#include "ccsim/sim/telemetry.hpp"
#include "ccsim/scenario/files.hpp"
#include "ccsim/version.hpp"
#include "run_metrics.hpp"
#include "run_summary.hpp"
#include "telemetry_row.hpp"

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

std::string phaseText(double t, const scenario::Trajectory& tr) {
  if (t < tr.start_s) return "waiting";
  if (t < tr.start_s + tr.duration_s) return "free-space motion";
  return "holding";
}

}  // namespace

namespace {
// capture.outcome, .reason, .attempts, .faults and the supervisor's transitions (docs/outputs.md): the controller's
// own decisions; a capture still pending when the run ends is `missed`, with what it was doing as the reason.
void writeOutcome(JsonObject& summary, const control::Controller& controller) {
  const control::ControlTargets& tg = controller.targets();
  if (*tg.outcome == '\0') return;
  const control::CaptureSupervisor* sup = controller.supervisor();
  const bool pending = std::string(tg.outcome) == "pending";
  summary.set("capture.outcome", pending ? std::string("missed") : std::string(tg.outcome));
  summary.set("capture.reason", std::string(pending ? (sup ? sup->finalReason() : "the run ended before the grasp")
                                                    : tg.outcome_reason));
  summary.set("capture.attempts", static_cast<long>(tg.attempts));
  summary.set("capture.faults", static_cast<long>(tg.faults));
  if (sup == nullptr) return;
  std::string events;
  for (std::size_t i = 0; i < std::min(sup->transitionCount(), control::CaptureSupervisor::kMaxTransitions); ++i) {
    const control::Transition& e = sup->transition(i);
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", e.t_s);
    if (!events.empty()) events += "; ";
    events += std::string(t) + " s " + control::phaseName(e.to) + " (" + e.reason + ")";
  }
  summary.set("capture.transitions", events);
  summary.set("capture.transition_count", static_cast<long>(sup->transitionCount()));
  summary.set("capture.approach_duration_s", tg.approach_duration_s);
  summary.set("capture.approach_wheel_torque_Nm", tg.approach_wheel_torque_Nm);
}
}  // namespace

fs::path dataDir() { return scenario::dataDir(); }

RunResult runScenario(const scenario::LoadedScenario& loaded, const RunOptions& opt) {
  const scenario::Scenario& s = loaded.scenario;
  const auto wall_start = std::chrono::steady_clock::now();

  // Everything that can fail at start-up fails before any output exists.
  if (s.system.dimension != "planar")
    throw std::runtime_error("system.dimension: " + s.system.dimension +
                             " systems are supported by `ccsim inspect` only: the plant is planar");
  // A rendered run has at least one frame (frame 0 at t = 0 needs a whole frame period after it): a shorter one wrote an
  // MP4 with no stream and said render.video: true.
  if (opt.render && s.render.enabled && std::floor(s.simulation.duration_s * s.render.fps + 1e-9) < 1) {
    const scenario::Node* sim = loaded.effective.find("simulation");
    const scenario::Node* d = sim ? sim->find("duration_s") : nullptr;
    throw scenario::ScenarioError({scenario::diagnostic(d ? d->origin : loaded.effective.origin, "simulation.duration_s",
                                                        "a rendered run needs at least one frame, 1 / render.fps = " +
                                                            std::to_string(1.0 / s.render.fps) +
                                                            " s (or run it with --no-render)")});
  }
  checkOutputPath(opt.out_dir, opt.force, Replace::kCcsimOutput);  // what --out names, before anything is simulated (docs/outputs.md)
  if (!s.source_path.empty()) refuseInputAsOutput(opt.out_dir, {s.source_path}, "--out");  // a run's own scenario.yaml
  throwIfInterrupted(0.0);
  plant::Plant plant(plant::describe(s));
  sensors::Sensors sensors(s);
  auto controller = control::makeController(s);
  auto estimator = estimation::makeEstimator(s);  // nullptr: the law sees the readings
  ports::SensorReadings estimate;
  const bool rendering = opt.render && s.render.enabled;
  const bool task_law = s.controller.law != "joint_pd";
  ports::SensorReadings readings;
  ports::ActuatorCommand command;
  Row row;
  sensors::Sensors::exact(plant.state(), readings);
  command.wheel_torque_Nm.assign(s.system.wheels.size(), 0.0);
  command.joint_torque_Nm.assign(s.system.arm.links.size(), 0.0);
  if (estimator) estimate = readings;
  fillRow(row, s, plant.state(), readings, estimator ? estimate : readings, command, controller->targets(),
          task_law);  // names the columns
  row.endNaming();
  const auto& columns = row.names();
  // The staging directory outlives the frame sink: on a failure the sink's render thread stops before the
  // directory is removed (it may be writing a snapshot into it).
  std::optional<StagedOutputDir> staged;
  FrameSink frames(s, columns, dataDir(), rendering);
  StagedOutputDir& out = staged.emplace(opt.out_dir, opt.force, Replace::kCcsimOutput);
  frames.open(out.staging());
  const std::string effective_yaml = scenario::emitYaml(loaded.effective);
  const std::string scenario_text = "# Effective scenario of this run (extends, --set overrides and defaults applied).\n"
                                    "# Source: " + s.source_path + "\n" + effective_yaml;
  writeTextFile(out.staging() / "scenario.yaml", scenario_text);
  // log.h5 (docs/outputs.md): the state at every frame time, rendered or not, and the telemetry.
  std::unique_ptr<log::LogWriter> state_log;
  if (s.outputs.log) {
    log::LogMeta meta;
    meta.ccsim_version = kVersion;
    meta.scenario_text = scenario_text;
    meta.scenario_sha256 = log::sha256Hex(scenario_text);
    meta.source_path = s.source_path;
    meta.controller = controller->name();
    meta.fps = s.render.fps;
    meta.telemetry_columns = columns;
    meta.joints = plant.state().joint_angle_rad.size();
    meta.wheels = plant.state().wheel_angle_rad.size();
    meta.panel_nodes = plant.state().panel_nodes_m.size();
    meta.ticks = s.outputs.log_ticks;
    state_log = log::openLogWriterProcess(out.staging() / "log.h5", meta);
  }
  std::int64_t rows_logged = 0;  // telemetry rows so far: what each logged frame's live panels had seen

  const double dt = s.simulation.step_s;
  const long n_steps = std::lround(s.simulation.duration_s / dt);
  const long ctrl_every = std::lround(1.0 / (s.controller.manipulator_rate_hz * dt));
  const long sc_every = std::lround(1.0 / (s.controller.spacecraft_rate_hz * dt));
  const long n_frames = static_cast<long>(std::floor(s.simulation.duration_s * s.render.fps + 1e-9));

  CsvWriter csv((out.staging() / "telemetry.csv").string(), columns);
  Metrics metrics;
  ContactMetrics contact;
  double max_free_ee_error_m = 0;
  Progress progress(s.simulation.duration_s, opt.quiet);
  const std::string law = controller->name();
  const std::size_t n_joints = s.system.arm.links.size();
  const double attitude_ref = s.system.base.angle_rad;

  long next_frame = 0;
  auto frameTime = [&](long j) { return static_cast<double>(j) / s.render.fps; };
  auto info = [&](double t) { return FrameInfo{law, phaseText(t, s.trajectory)}; };
  CaptureMetrics capture(s.metrics.capture, static_cast<double>(n_steps) * dt);
  SaturationCounts saturation;
  bool held = false;  // the gripper holds the target (after the last plant step)
  // Frame j to the renderer and the log.
  auto emitFrame = [&](const plant::PlantState& st, double t_frame) {
    const FrameInfo fi = info(t_frame);
    if (state_log) state_log->frame(next_frame, rows_logged, fi.phase, st);
    frames.frame(next_frame++, st, fi);
  };
  if (n_frames > 0) emitFrame(plant.state(), 0.0);
  plant::PlantState previous;
  long tick = 0;
  for (long k = 0; k < n_steps; ++k) {
    // SIGINT, SIGTERM, SIGHUP: the exception unwinds the frame sink (its threads stop) before the staging dir.
    throwIfInterrupted(plant.time_s());
    // The whole state is read at control ticks and around frames only; every plant step checks the contact
    // (below) and its own divergence. Momentum and attitude metrics are sampled at the control rate.
    if (k % ctrl_every == 0) {
      const plant::PlantState& st = plant.state();
      const double attitude_error_deg = std::remainder(st.base.angle_rad - attitude_ref, 2 * M_PI) * kRadToDeg;
      metrics.observe(st, attitude_error_deg);
      const bool spacecraft_tick = k % sc_every == 0;
      sensors.sample(st, spacecraft_tick, readings);
      // The estimator sees the readings and the command held since the last tick; the law sees its estimate.
      if (estimator) estimator->update(readings, command, spacecraft_tick, estimate);
      const ports::SensorReadings& seen = estimator ? estimate : readings;
      controller->update(seen, spacecraft_tick, command);
      plant.setCommand(command);
      if (s.system.gripper.enabled) capture.observe(st);
      saturation.observe(st);
      if (state_log && s.outputs.log_ticks) state_log->tick(st);
      if (tick++ % s.outputs.telemetry_every_ticks == 0) {
        fillRow(row, s, st, readings, seen, command, controller->targets(), task_law);
        csv.row(row.values());
        frames.record(row.values());
        if (state_log) state_log->row(row.values());
        ++rows_logged;
      }
      const auto& tg = controller->targets();
      if (task_law && contact.first_time_s < 0)
        max_free_ee_error_m = std::max(max_free_ee_error_m, std::hypot(st.ee.position_m[0] - tg.ee_pose[0],
                                                                       st.ee.position_m[1] - tg.ee_pose[1]));
      for (std::size_t j = 0; j < n_joints && !task_law; ++j)
        metrics.max_joint_error_deg = std::max(
            metrics.max_joint_error_deg,
            std::fabs(st.joint_angle_rad[j] - controller->targets().joint_angle_rad[j]) * kRadToDeg);
    }
    // Keep the state before the step only when a frame falls inside it (interpolation needs both ends).
    if (next_frame < n_frames && frameTime(next_frame) <= static_cast<double>(k + 1) * dt + 1e-12)
      previous = plant.state();
    plant.step();
    held = held || plant.gripperHolding();  // from the step the grasp engaged in
    sensors.observeContactStep(plant.contactForce_N());
    contact.observe(plant.time_s(), plant.contactForce_N(), dt, s.simulation.duration_s - 1.0, held);
    progress.update(plant.time_s());
    // Frames whose time falls in (t_prev, t_now]: the state at exactly j / fps.
    while (next_frame < n_frames) {
      const double t_frame = frameTime(next_frame);
      const double t_now = plant.time_s();
      if (t_frame > t_now + 1e-12) break;
      const double alpha = (t_frame - previous.t_s) / (t_now - previous.t_s);
      emitFrame(plant::interpolate(previous, plant.state(), std::clamp(alpha, 0.0, 1.0)), t_frame);
    }
  }
  const plant::PlantState& final_state = plant.state();
  metrics.observe(final_state, std::remainder(final_state.base.angle_rad - attitude_ref, 2 * M_PI) * kRadToDeg);
  throwIfInterrupted(plant.time_s());  // not worth finishing the video for
  progress.finish();
  csv.close();
  frames.finish();
  if (state_log) state_log->close();

  if (s.system.gripper.enabled) capture.observe(final_state);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  JsonObject summary = summarise(RunRecord{.scenario = s,
                                                 .law = law,
                                                 .effective_yaml = effective_yaml,
                                                 .final_state = final_state,
                                                 .steps = n_steps,
                                                 .wall_s = wall_s,
                                                 .task_law = task_law,
                                                 .metrics = metrics,
                                                 .contact = contact,
                                                 .capture = capture,
                                                 .max_free_ee_error_m = max_free_ee_error_m,
                                                 .rendering = rendering,
                                                 .frames = next_frame});
  saturation.write(summary, s);
  if (s.system.gripper.enabled) writeOutcome(summary, *controller);
  writeTextFile(out.staging() / "summary.json", summary.dump());
  throwIfInterrupted(plant.time_s());  // from here on the run is complete: a later signal does not undo it
  out.commit();
  return RunResult{out.final(), n_steps, rendering ? next_frame : 0L, wall_s};
}

}  // namespace ccsim::sim
