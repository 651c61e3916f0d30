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
#include "run_files.hpp"
#include "run_summary.hpp"
#include "frame_clock.hpp"
#include "spatial_run.hpp"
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


fs::path dataDir() { return scenario::dataDir(); }

namespace {

// Everything that can fail before the run starts fails before any output exists.
void checkRunnable(const scenario::LoadedScenario& loaded, const RunOptions& opt) {
  const scenario::Scenario& s = loaded.scenario;
  // A rendered run has at least one frame (frame 0 at t = 0 needs a whole frame period after it); a shorter one would
  // write an MP4 with no stream.
  if (opt.render && s.render.enabled && std::floor(s.simulation.duration_s * s.render.fps + 1e-9) < 1) {
    const scenario::Node* sim = loaded.effective.find("simulation");
    const scenario::Node* d = sim ? sim->find("duration_s") : nullptr;
    throw scenario::ScenarioError({scenario::diagnostic(d ? d->origin : loaded.effective.origin, "simulation.duration_s",
                                                        "a rendered run needs at least one frame, 1 / render.fps = " +
                                                            std::to_string(1.0 / s.render.fps) +
                                                            " s (or run it with --no-render)")});
  }
  checkRunOutput(s, opt);
}

// log.h5 (docs/outputs.md): the state at every frame time, rendered or not, and the telemetry.
std::unique_ptr<log::LogWriter> openStateLog(const scenario::Scenario& s, const std::string& scenario_text,
                                             const std::string& law, const std::vector<std::string>& columns,
                                             const plant::PlantState& st, const fs::path& staging) {
  if (!s.outputs.log) return nullptr;
  log::LogMeta meta = runLogMeta(s, scenario_text, law, columns);
  meta.joints = st.joint_angle_rad.size();
  meta.wheels = st.wheel_angle_rad.size();
  meta.panel_nodes = st.panel_nodes_m.size();
  return log::openLogWriterProcess(staging / "log.h5", meta);
}

// One run: the plant, its sensors, estimator and law, what they exchange, and what the outputs collect. The members
// are built in the order a run needs them: the staging directory outlives the frame sink (on a failure the sink's
// render thread stops before the directory is removed: it may be writing a snapshot into it).
class RunLoop {
 public:
  RunLoop(const scenario::LoadedScenario& loaded, const RunOptions& opt)
      : s_(loaded.scenario),
        plant_(plant::describe(s_)),
        sensors_(s_),
        controller_(control::makeController(s_)),
        estimator_(estimation::makeEstimator(s_)),
        rendering_(opt.render && s_.render.enabled),
        task_law_(s_.controller.law != "joint_pd"),
        law_(controller_->name()) {
    sensors::Sensors::exact(plant_.state(), readings_);
    command_.wheel_torque_Nm.assign(s_.system.wheels.size(), 0.0);
    command_.joint_torque_Nm.assign(s_.system.arm.links.size(), 0.0);
    if (estimator_) estimate_ = readings_;
    fillRow(row_, s_, plant_.state(), readings_, estimator_ ? estimate_ : readings_, command_, controller_->targets(),
            task_law_);  // names the columns
    row_.endNaming();
    frames_.emplace(s_, row_.names(), dataDir(), rendering_);
    outputs::StagedOutputDir& out = staged_.emplace(opt.out_dir, opt.force, outputs::Replace::kCcsimOutput);
    frames_->open(out.staging());
    effective_yaml_ = scenario::emitYaml(loaded.effective);
    const std::string scenario_text = runScenarioText(s_, effective_yaml_);
    outputs::writeTextFile(out.staging() / "scenario.yaml", scenario_text);
    state_log_ = openStateLog(s_, scenario_text, law_, row_.names(), plant_.state(), out.staging());
    csv_.emplace((out.staging() / "telemetry.csv").string(), row_.names());
    progress_.emplace(s_.simulation.duration_s, opt.quiet);
  }

  // The fixed-step loop (runner.hpp): a control tick on every manipulator tick, then one plant step and the frames
  // that fall in it.
  void run() {
    clock_.start(plant_.state(), [this](const plant::PlantState& st, double t, long j) { emitFrame(st, t, j); });
    for (long k = 0; k < n_steps_; ++k) {
      // SIGINT, SIGTERM, SIGHUP: the exception unwinds the frame sink (its threads stop) before the staging dir.
      outputs::throwIfInterrupted(plant_.time_s());
      // The whole state is read at control ticks and around frames only; every plant step checks the contact
      // (below) and its own divergence. Momentum and attitude metrics are sampled at the control rate.
      if (k % control_every_ == 0) controlTick(k % spacecraft_every_ == 0);
      plantStep(k);
    }
  }

  // The final state into the metrics, the outputs closed, summary.json written and the directory moved into place.
  RunResult finish(std::chrono::steady_clock::time_point wall_start) {
    const plant::PlantState& final_state = plant_.state();
    metrics_.observe(final_state, attitudeErrorDeg(final_state));
    outputs::throwIfInterrupted(plant_.time_s());  // not worth finishing the video for
    progress_->finish();
    csv_->close();
    frames_->finish();
    if (state_log_) state_log_->close();
    if (s_.system.gripper.enabled) capture_.observe(final_state);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    JsonObject summary = summarise(RunRecord{.scenario = s_,
                                             .law = law_,
                                             .effective_yaml = effective_yaml_,
                                             .final_state = final_state,
                                             .steps = n_steps_,
                                             .wall_s = wall_s,
                                             .task_law = task_law_,
                                             .metrics = metrics_,
                                             .contact = contact_,
                                             .capture = capture_,
                                             .max_free_ee_error_m = max_free_ee_error_m_,
                                             .rendering = rendering_,
                                             .frames = clock_.next()});
    saturation_.write(summary, s_);
    if (s_.system.gripper.enabled) writeOutcome(summary, *controller_);
    outputs::StagedOutputDir& out = *staged_;
    outputs::writeTextFile(out.staging() / "summary.json", summary.dump());
    outputs::throwIfInterrupted(plant_.time_s());  // from here on the run is complete: a later signal does not undo it
    out.commit();
    return RunResult{out.final(), n_steps_, rendering_ ? clock_.next() : 0L, wall_s};
  }

 private:
  double attitudeErrorDeg(const plant::PlantState& st) const {
    return std::remainder(st.base.angle_rad - attitude_ref_, 2 * M_PI) * kRadToDeg;
  }

  // Sensors, estimator and law on the state before this step; the command held by the plant; the tick's telemetry.
  void controlTick(bool spacecraft_tick) {
    const plant::PlantState& st = plant_.state();
    metrics_.observe(st, attitudeErrorDeg(st));
    sensors_.sample(st, spacecraft_tick, readings_);
    // The estimator sees the readings and the command held since the last tick; the law sees its estimate.
    if (estimator_) estimator_->update(readings_, command_, spacecraft_tick, estimate_);
    const ports::SensorReadings& seen = estimator_ ? estimate_ : readings_;
    controller_->update(seen, spacecraft_tick, command_);
    plant_.setCommand(command_);
    if (s_.system.gripper.enabled) capture_.observe(st);
    saturation_.observe(st);
    if (state_log_ && s_.outputs.log_ticks) state_log_->tick(st);
    if (tick_++ % s_.outputs.telemetry_every_ticks == 0) {
      fillRow(row_, s_, st, readings_, seen, command_, controller_->targets(), task_law_);
      csv_->row(row_.values());
      frames_->record(row_.values());
      if (state_log_) state_log_->row(row_.values());
      ++rows_logged_;
    }
    const auto& tg = controller_->targets();
    if (task_law_ && contact_.first_time_s < 0)
      max_free_ee_error_m_ = std::max(max_free_ee_error_m_, std::hypot(st.ee.position_m[0] - tg.ee_pose[0],
                                                                       st.ee.position_m[1] - tg.ee_pose[1]));
    for (std::size_t j = 0; j < n_joints_ && !task_law_; ++j)
      metrics_.max_joint_error_deg =
          std::max(metrics_.max_joint_error_deg, std::fabs(st.joint_angle_rad[j] - tg.joint_angle_rad[j]) * kRadToDeg);
  }

  // Plant step k, the contact metrics of every step, and the frames whose time falls in (t_k, t_k+1]: the state at
  // exactly j / fps, interpolated between the step's two ends.
  void plantStep(long k) {
    const double dt = s_.simulation.step_s;
    // Keep the state before the step only when a frame falls inside it (interpolation needs both ends).
    if (clock_.inStep(k, dt)) previous_ = plant_.state();
    plant_.step();
    held_ = held_ || plant_.gripperHolding();  // from the step the grasp engaged in
    sensors_.observeContactStep(plant_.contactForce_N());
    contact_.observe(plant_.time_s(), plant_.contactForce_N(), dt, s_.simulation.duration_s - 1.0, held_);
    progress_->update(plant_.time_s());
    clock_.due(previous_, plant_.time_s(), [this]() -> const plant::PlantState& { return plant_.state(); },
               [this](const plant::PlantState& st, double t, long j) { emitFrame(st, t, j); });
  }

  // Frame j to the renderer and the log.
  void emitFrame(const plant::PlantState& st, double t_frame, long j) {
    const FrameInfo fi{law_, phaseText(t_frame, s_.trajectory)};
    if (state_log_) state_log_->frame(j, rows_logged_, fi.phase, st);
    frames_->frame(j, st, fi);
  }

  const scenario::Scenario& s_;
  plant::Plant plant_;
  sensors::Sensors sensors_;
  std::unique_ptr<control::Controller> controller_;
  std::unique_ptr<estimation::Estimator> estimator_;  // null: the law sees the readings
  const bool rendering_, task_law_;
  const std::string law_;
  ports::SensorReadings readings_, estimate_;
  ports::ActuatorCommand command_;
  Row row_;
  std::optional<outputs::StagedOutputDir> staged_;
  std::optional<FrameSink> frames_;
  std::string effective_yaml_;
  std::unique_ptr<log::LogWriter> state_log_;
  std::int64_t rows_logged_ = 0;  // telemetry rows so far: what each logged frame's live panels had seen
  const long n_steps_ = std::lround(s_.simulation.duration_s / s_.simulation.step_s);
  const long control_every_ = std::lround(1.0 / (s_.controller.manipulator_rate_hz * s_.simulation.step_s));
  const long spacecraft_every_ = std::lround(1.0 / (s_.controller.spacecraft_rate_hz * s_.simulation.step_s));
  const long n_frames_ = static_cast<long>(std::floor(s_.simulation.duration_s * s_.render.fps + 1e-9));
  FrameClock clock_{static_cast<double>(s_.render.fps), n_frames_};
  std::optional<CsvWriter> csv_;
  Metrics metrics_;
  ContactMetrics contact_;
  double max_free_ee_error_m_ = 0;
  std::optional<Progress> progress_;
  const std::size_t n_joints_ = s_.system.arm.links.size();
  const double attitude_ref_ = s_.system.base.angle_rad;
  CaptureMetrics capture_{s_.metrics.capture, static_cast<double>(n_steps_) * s_.simulation.step_s};
  SaturationCounts saturation_;
  bool held_ = false;  // the gripper holds the target (after the last plant step)
  plant::PlantState previous_;
  long tick_ = 0;
};

}  // namespace

RunResult runScenario(const scenario::LoadedScenario& loaded, const RunOptions& opt) {
  if (loaded.scenario.system.dimension == "spatial") return runSpatialScenario(loaded, opt);
  const auto wall_start = std::chrono::steady_clock::now();
  checkRunnable(loaded, opt);
  outputs::throwIfInterrupted(0.0);
  RunLoop loop(loaded, opt);
  loop.run();
  return loop.finish(wall_start);
}

}  // namespace ccsim::sim
