// `ccsim run` of a spatial system: spatial_run.hpp.
#include "spatial_run.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/control/spatial_joint_pd.hpp"
#include "ccsim/control/spatial_task_law.hpp"
#include "ccsim/estimation/spatial_estimator.hpp"
#include "ccsim/log/run_log.hpp"
#include "ccsim/model/arrays.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/sim/frame_sink.hpp"
#include "ccsim/sim/progress.hpp"
#include "ccsim/sim/runner.hpp"
#include "ccsim/sim/summary_json.hpp"
#include "ccsim/sensors/spatial_sensors.hpp"
#include "ccsim/sim/telemetry.hpp"
#include "actuator_telemetry.hpp"
#include "frame_clock.hpp"
#include "telemetry_row.hpp"
#include "run_files.hpp"

namespace ccsim::sim {
namespace {

using plant::SpatialPlantState;

// What a spatial run cannot do yet is refused before any output exists, naming what to set (the law's and the sensors'
// own refusals when the run builds its loop, still before any output).
void checkSpatialRunnable(const scenario::Scenario& s, const RunOptions& opt) {
  // The spatial plant has the joint brakes, but no spatial law commands them (in the plane the capture supervisor
  // does): refused rather than fitted and never used.
  if (s.system.arm.brakes.enabled)
    throw std::runtime_error("system.arm.brakes.enabled: no spatial law commands the joint brakes yet (in the plane "
                             "the capture supervisor does)");
  if (opt.render && s.render.enabled && std::floor(s.simulation.duration_s * s.render.fps + 1e-9) < 1)
    throw std::runtime_error("simulation.duration_s: a rendered run needs at least one frame, 1 / render.fps = " +
                             std::to_string(1.0 / s.render.fps) + " s (or run it with --no-render)");
  checkRunOutput(s, opt);
}

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// One pose's columns: its position and its quaternion (W from the body), `names` the seven column names.
void addPose(Row& r, const char* const (&names)[7], const plant::SpatialPose& p) {
  for (int i = 0; i < 3; ++i) r.add(names[i], p.position_m[static_cast<std::size_t>(i)]);
  for (int i = 0; i < 4; ++i) r.add(names[3 + i], p.orientation[static_cast<std::size_t>(i)]);
}
void addTriple(Row& r, const char* const (&names)[3], const std::array<double, 3>& v) {
  for (int i = 0; i < 3; ++i) r.add(names[i], v[static_cast<std::size_t>(i)]);
}

// The true state's columns of telemetry.csv (docs/outputs.md, "Spatial runs"), named and filled by the same code (Row).
void addStateColumns(Row& r, const SpatialPlantState& st, bool limits) {
  r.add("t_s", st.t_s);
  addPose(r, {"base_x_m", "base_y_m", "base_z_m", "base_qw", "base_qx", "base_qy", "base_qz"}, st.base);
  addTriple(r, {"base_v_x_mps", "base_v_y_mps", "base_v_z_mps"}, st.base_velocity_mps);
  addTriple(r, {"base_w_x_radps", "base_w_y_radps", "base_w_z_radps"}, st.base_angular_velocity_W_radps);
  for (std::size_t w = 0; w < st.wheel_rate_radps.size(); ++w) r.add("wheel", w + 1, "_rate_radps", st.wheel_rate_radps[w]);
  for (std::size_t j = 0; j < st.joint_angle_rad.size(); ++j) r.add("q", j + 1, "_rad", st.joint_angle_rad[j]);
  for (std::size_t j = 0; j < st.joint_rate_radps.size(); ++j) r.add("qd", j + 1, "_radps", st.joint_rate_radps[j]);
  addPose(r, {"ee_x_m", "ee_y_m", "ee_z_m", "ee_qw", "ee_qx", "ee_qy", "ee_qz"}, st.ee);
  if (st.has_target) {
    addPose(r, {"target_x_m", "target_y_m", "target_z_m", "target_qw", "target_qx", "target_qy", "target_qz"},
            st.target);
    addTriple(r, {"target_v_x_mps", "target_v_y_mps", "target_v_z_mps"}, st.target_velocity_mps);
    addTriple(r, {"target_w_x_radps", "target_w_y_radps", "target_w_z_radps"}, st.target_angular_velocity_W_radps);
    r.add("contact_force_N", st.contact_force_N);
    addTriple(r, {"contact_force_x_N", "contact_force_y_N", "contact_force_z_N"}, st.contact_force_W_N);
    addTriple(r, {"contact_moment_x_Nm", "contact_moment_y_Nm", "contact_moment_z_Nm"}, st.contact_moment_W_Nm);
    r.add("gripper_state", st.gripper_state);
  }
  if (st.has_slosh) addTriple(r, {"slosh_x_m", "slosh_y_m", "slosh_z_m"}, st.slosh_displacement_m);  // base axes
  if (st.has_panel) {  // the tip's deflection from the undeformed panel the base carries, in the panel's frame
    r.add("panel_tip_deflection_m", st.panel_tip_deflection_m);
    r.add("panel_tip_edgewise_m", st.panel_tip_edgewise_m);
    r.add("panel_tip_twist_rad", st.panel_tip_twist_rad);
  }
  addTriple(r, {"momentum_x_Ns", "momentum_y_Ns", "momentum_z_Ns"}, st.momentum_Ns);
  addTriple(r, {"angular_momentum_x_Nms", "angular_momentum_y_Nms", "angular_momentum_z_Nms"}, st.angular_momentum_Nms);
  r.add("kinetic_energy_J", st.kinetic_energy_J);
  if (limits) {  // the drives limiting their output in the step before the row (as the planar run's columns)
    for (std::size_t j = 0; j < st.joint_torque_saturated.size(); ++j)
      r.add("sat_tau", j + 1, "", st.joint_torque_saturated[j] ? 1.0 : 0.0);
    for (std::size_t w = 0; w < st.wheel_torque_saturated.size(); ++w) {
      r.add("sat_rw", w + 1, "_torque", st.wheel_torque_saturated[w] ? 1.0 : 0.0);
      r.add("sat_rw", w + 1, "_speed", st.wheel_speed_saturated[w] ? 1.0 : 0.0);
    }
  }
}

// The closed loop (controller.law other than none): the sensors, the estimator (controller.estimator.type: kalman) or
// the readings as they are, the law (a task-space law, or joint_pd), its command held on the plant until the next
// manipulator tick.
struct SpatialLoop {
  sensors::SpatialSensors sensors;
  std::unique_ptr<estimation::SpatialEstimator> estimator;  // null: the law sees the readings
  std::unique_ptr<control::SpatialTaskController> law;      // mbpd, impedance, ccc
  std::unique_ptr<control::SpatialJointPd> joint_pd;        // joint_pd (one of the two)
  ports::SpatialSensorReadings readings, estimate;
  ports::ActuatorCommand command;
  explicit SpatialLoop(const scenario::Scenario& s) : sensors(s), estimator(estimation::makeSpatialEstimator(s)) {
    if (s.controller.law == "joint_pd")
      joint_pd = control::makeSpatialJointPd(s);
    else
      law = control::makeSpatialController(s);
    command.wheel_torque_Nm.assign(s.system.spatial.wheels.size(), 0.0);  // before the first tick: the actuators off
    command.joint_torque_Nm.assign(s.system.spatial.links.size(), 0.0);
  }
  void tick(const SpatialPlantState& st, bool spacecraft_tick, plant::SpatialPlant& plant) {
    sensors.sample(st, spacecraft_tick, readings);
    if (estimator) estimator->update(readings, command, estimate);
    const ports::SpatialSensorReadings& seen = estimator ? estimate : readings;
    if (joint_pd)
      joint_pd->update(seen, spacecraft_tick, command);
    else
      law->update(seen, spacecraft_tick, command);
    plant.setTorques(command.wheel_torque_Nm, command.joint_torque_Nm);
  }
  double contactWeight() const { return law ? law->targets().contact_weight : 0.0; }
  // The law's columns: the commands it sent on the tick, then a task law's path, its errors as it measured them (the
  // attitude's: a rotation vector in W on the quaternion, the ZYX angles' errors on the Euler angles), w2 and |F_des|;
  // joint_pd's path (q<j>_d_rad) and attitude error (a rotation vector in W).
  void addColumns(Row& r) const {
    for (std::size_t w = 0; w < command.wheel_torque_Nm.size(); ++w)
      r.add("wheel", w + 1, "_torque_Nm", command.wheel_torque_Nm[w]);
    for (std::size_t j = 0; j < command.joint_torque_Nm.size(); ++j) r.add("tau", j + 1, "_Nm", command.joint_torque_Nm[j]);
    if (joint_pd) {
      const control::SpatialJointPdTargets& t = joint_pd->targets();
      for (Eigen::Index j = 0; j < t.q_d.size(); ++j) r.add("q", static_cast<std::size_t>(j) + 1, "_d_rad", t.q_d(j));
      r.add("e_base_x_rad", t.e_base(0));
      r.add("e_base_y_rad", t.e_base(1));
      r.add("e_base_z_rad", t.e_base(2));
      return;
    }
    const control::SpatialTaskTargets& t = law->targets();
    static const char* const kNames[] = {"ee_d_x_m",    "ee_d_y_m",     "ee_d_z_m",     "ee_d_roll_rad",
                                         "ee_d_pitch_rad", "ee_d_yaw_rad", "e_base_x_rad", "e_base_y_rad",
                                         "e_base_z_rad", "e_ee_x_m",     "e_ee_y_m",     "e_ee_z_m",
                                         "e_ee_rx_rad",  "e_ee_ry_rad",  "e_ee_rz_rad"};
    for (int i = 0; i < 3; ++i) r.add(kNames[i], t.ee_position_d(i));
    for (int i = 0; i < 3; ++i) r.add(kNames[3 + i], t.ee_euler_d(i));
    for (int i = 0; i < 9; ++i) r.add(kNames[6 + i], t.e(i));
    r.add("contact_weight", t.contact_weight);
    r.add("desired_force_N", t.desired_force_N);
  }
};


// summary.json's reach.* and attitude.* of a controlled run, from the true state: the EE's distance and angle from
// its goal at the end, the base's largest and final turn from its initial attitude, the largest commands.
// joint_pd's instead of reach.*: joints.max_tracking_error_deg (the planar run's key: the largest joint's distance from
// the path at a tick) and joints.final_error_deg (the largest from the goal at the end).
struct ReachMetrics {
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  Eigen::Quaterniond goal_orientation = Eigen::Quaterniond::Identity(), base0 = Eigen::Quaterniond::Identity();
  bool started = false, hold_ee_orientation = true, joint_space = false;
  double max_attitude_rad = 0, attitude_rad = 0, position_m = 0, orientation_rad = 0;
  double max_joint_Nm = 0, max_wheel_Nm = 0, max_tracking_rad = 0, final_joint_rad = 0;
  std::vector<double> joint_goal;
  explicit ReachMetrics(const scenario::Scenario& s)
      : joint_space(s.controller.law == "joint_pd"), joint_goal(s.trajectory.joint_goal_rad) {
    const auto& g = s.trajectory.ee_goal_xyz_m;
    goal = Eigen::Vector3d(g[0], g[1], g[2]);
    hold_ee_orientation = !s.trajectory.has_ee_goal_rpy;
    const auto& a = s.trajectory.ee_goal_rpy_rad;
    goal_orientation = Eigen::Quaterniond(model::rotationZyx(Eigen::Vector3d(a[0], a[1], a[2])));
  }
  // `q_d`: joint_pd's path at this tick (null: the final state, no tick).
  void observe(const SpatialPlantState& st, const ports::ActuatorCommand& cmd, const Eigen::VectorXd* q_d) {
    if (!started) {
      base0 = model::toQuaternion(st.base.orientation);
      if (hold_ee_orientation) goal_orientation = model::toQuaternion(st.ee.orientation);
      started = true;
    }
    attitude_rad = model::toQuaternion(st.base.orientation).angularDistance(base0);
    max_attitude_rad = std::max(max_attitude_rad, attitude_rad);
    position_m = (Eigen::Vector3d(st.ee.position_m[0], st.ee.position_m[1], st.ee.position_m[2]) - goal).norm();
    orientation_rad = model::toQuaternion(st.ee.orientation).angularDistance(goal_orientation);
    for (double t : cmd.joint_torque_Nm) max_joint_Nm = std::max(max_joint_Nm, std::fabs(t));
    for (double t : cmd.wheel_torque_Nm) max_wheel_Nm = std::max(max_wheel_Nm, std::fabs(t));
    final_joint_rad = 0;
    for (std::size_t j = 0; j < st.joint_angle_rad.size() && j < joint_goal.size(); ++j) {
      final_joint_rad = std::max(final_joint_rad, std::fabs(st.joint_angle_rad[j] - joint_goal[j]));
      if (q_d != nullptr && static_cast<Eigen::Index>(j) < q_d->size())
        max_tracking_rad = std::max(max_tracking_rad, std::fabs(st.joint_angle_rad[j] - (*q_d)(static_cast<Eigen::Index>(j))));
    }
  }
  void write(JsonObject& summary) const {
    constexpr double kDeg = 180 / M_PI;
    if (joint_space) {
      summary.set("joints.max_tracking_error_deg", max_tracking_rad * kDeg);
      summary.set("joints.final_error_deg", final_joint_rad * kDeg);
    } else {
      summary.set("reach.final_position_error_m", position_m);
      summary.set("reach.final_orientation_error_deg", orientation_rad * kDeg);
    }
    summary.set("attitude.max_error_deg", max_attitude_rad * kDeg);
    summary.set("attitude.final_error_deg", attitude_rad * kDeg);
    summary.set("torque.max_joint_Nm", max_joint_Nm);
    summary.set("torque.max_wheel_Nm", max_wheel_Nm);
  }
};

// The running maxima of summary.json's momentum.* (the planar run's keys, with 3-D vectors), energy.* and the contact.
struct SpatialMetrics {
  bool have_initial = false;
  plant::Vec3 p0{}, l0{};
  double max_scale_p = 0, max_scale_l = 0, max_dp = 0, max_dl = 0, peak_force_N = 0;
  // The energy (J): the bodies' kinetic energy and the slosh's and the panel's springs' potential, constant too with the
  // actuators off and no damping (the slosh's b_s dissipates it, and the panel's implicit step, ζ ≈ π f dt).
  double ke0 = 0, e0 = 0, max_dke = 0;
  static double energy(const SpatialPlantState& st) {
    return st.kinetic_energy_J + st.slosh_potential_J + st.panel_potential_J;
  }
  void observe(const SpatialPlantState& st) {
    if (!have_initial) {
      p0 = st.momentum_Ns;
      l0 = st.angular_momentum_Nms;
      ke0 = st.kinetic_energy_J;
      e0 = energy(st);
      have_initial = true;
    }
    max_scale_p = std::max(max_scale_p, st.momentum_scale_Ns);
    max_scale_l = std::max(max_scale_l, st.angular_momentum_scale_Nms);
    max_dp = std::max(max_dp, norm3(st.momentum_Ns[0] - p0[0], st.momentum_Ns[1] - p0[1], st.momentum_Ns[2] - p0[2]));
    max_dl = std::max(max_dl, norm3(st.angular_momentum_Nms[0] - l0[0], st.angular_momentum_Nms[1] - l0[1],
                                    st.angular_momentum_Nms[2] - l0[2]));
    peak_force_N = std::max(peak_force_N, st.contact_force_N);
    max_dke = std::max(max_dke, std::fabs(energy(st) - e0));
  }
  double relDrift() const {
    return std::max(max_scale_p > 0 ? max_dp / max_scale_p : 0.0, max_scale_l > 0 ? max_dl / max_scale_l : 0.0);
  }
  // momentum.*, energy.* (the drift only with the actuators off: a law's torques do work, the change is theirs) and
  // contact.peak_force_N, with `last` the final state.
  void write(JsonObject& summary, const SpatialPlantState& last, bool law) const {
    summary.set("momentum.max_rel_drift", relDrift());
    summary.set("momentum.max_linear_drift_Ns", max_dp);
    summary.set("momentum.max_angular_drift_Nms", max_dl);
    summary.set("energy.initial_kinetic_J", ke0);
    summary.set("energy.final_kinetic_J", last.kinetic_energy_J);
    if (!law) {
      summary.set("energy.max_drift_J", max_dke);  // from rest the relative drift has no scale
      summary.set("energy.max_rel_drift", e0 > 0 ? max_dke / e0 : 0.0);
    }
    if (last.has_target) summary.set("contact.peak_force_N", peak_force_N);
  }
};

// The caption's phase: the law's contact weight, else the plant's contact.
std::string spatialPhase(const SpatialPlantState& st, const std::optional<SpatialLoop>& loop) {
  if (!loop) return "actuators off";
  if (loop->contactWeight() > 0 || st.contact_force_N > 0) return "contact";
  return "free space";
}

// The closed loop of a law other than none. The law and the sensors throw std::invalid_argument naming the key: not a
// bad scenario (validation has passed), what a spatial run cannot do yet.
void buildLoop(const scenario::Scenario& s, std::optional<SpatialLoop>& loop) {
  try {
    loop.emplace(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

// log.h5 of a spatial run (docs/outputs.md "log.h5"): format 2, its states the spatial plant's.
std::unique_ptr<log::LogWriter> openSpatialLog(const scenario::Scenario& s, const std::string& scenario_text,
                                               const std::vector<std::string>& columns, const SpatialPlantState& st,
                                               const std::filesystem::path& staging) {
  if (!s.outputs.log) return nullptr;
  log::LogMeta meta = runLogMeta(s, scenario_text, s.controller.law, columns);
  meta.spatial = true;
  meta.joints = st.joint_angle_rad.size();
  meta.wheels = st.wheel_angle_rad.size();
  meta.has_target = st.has_target;
  meta.has_slosh = st.has_slosh;
  meta.panel_nodes = st.panel_nodes_m.size();
  return log::openLogWriterProcess(staging / "log.h5", meta);
}

// summary.json's spatial keys (docs/outputs.md, "Spatial runs"), after the run's identity.
void writeSpatialSummary(JsonObject& summary, const scenario::Scenario& s, const SpatialPlantState& last,
                         const SpatialMetrics& metrics, const std::optional<ReachMetrics>& reach,
                         const SaturationCounts& saturation, bool with_law) {
  summary.set("system.dimension", std::string("spatial"));
  metrics.write(summary, last, with_law);
  if (reach) reach->write(summary);
  saturation.write(summary, s.system.actuators.limits, s.system.spatial.links.size(), s.system.spatial.wheels.size());
}

}  // namespace

RunResult runSpatialScenario(const scenario::LoadedScenario& loaded, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const scenario::Scenario& s = loaded.scenario;
  checkSpatialRunnable(s, opt);
  plant::SpatialPlant plant(plant::describeSpatial(s));
  plant.setTorques(std::vector<double>(s.system.spatial.wheels.size(), 0.0),  // law none: the actuators off all run
                   std::vector<double>(s.system.spatial.links.size(), 0.0));
  std::optional<SpatialLoop> loop;
  std::optional<ReachMetrics> reach;
  if (s.controller.law != "none") {
    buildLoop(s, loop);
    reach.emplace(s);
  }
  // The frame sink starts the renderer before any output exists; the staging directory outlives it (its render thread
  // may be writing a snapshot into it when a run fails).
  const bool rendering = opt.render && s.render.enabled;
  const scenario::Scenario film = spatialFilmScenario(s, opt.quiet || !rendering);
  SpatialPlantState st = plant.state();
  const bool limits = s.system.actuators.limits;
  Row telemetry;  // named on the first state, then filled in the same order
  auto fillRow = [&]() {
    telemetry.begin();
    addStateColumns(telemetry, st, limits);
    if (loop) loop->addColumns(telemetry);
  };
  fillRow();
  telemetry.endNaming();
  const std::vector<std::string>& names = telemetry.names();
  std::optional<outputs::StagedOutputDir> staged;
  std::optional<FrameSink> frames;
  frames.emplace(film, names, dataDir(), rendering);
  outputs::StagedOutputDir& out = staged.emplace(opt.out_dir, opt.force, outputs::Replace::kCcsimOutput);
  frames->open(out.staging());
  const std::string effective_yaml = scenario::emitYaml(loaded.effective);
  const std::string scenario_text = runScenarioText(s, effective_yaml);
  outputs::writeTextFile(out.staging() / "scenario.yaml", scenario_text);
  std::unique_ptr<log::LogWriter> state_log = openSpatialLog(s, scenario_text, names, st, out.staging());
  CsvWriter csv((out.staging() / "telemetry.csv").string(), names);
  // Frame j is the state at exactly j / fps, interpolated between the ends of the step it falls in (as the planar
  // run's); taken when the run renders or logs.
  const long n_frames = rendering || state_log
                            ? static_cast<long>(std::floor(s.simulation.duration_s * s.render.fps + 1e-9))
                            : 0;
  FrameClock clock(static_cast<double>(s.render.fps), n_frames);
  std::int64_t rows_logged = 0;  // telemetry rows so far: what each logged frame had seen
  auto emitFrame = [&](const SpatialPlantState& now, double /*t_frame*/, long j) {
    const FrameInfo info{s.controller.law, spatialPhase(now, loop)};
    if (state_log) state_log->frame(j, rows_logged, info.phase, now);
    frames->spatialFrame(j, now, info);
  };
  SpatialPlantState previous;
  clock.start(st, emitFrame);
  // The state after the last step, built once when first asked for (by a control tick, the frame before a step, or a
  // frame due after it) and dropped when the plant steps: state() is a pure read.
  std::optional<SpatialPlantState> after;
  auto stateNow = [&]() -> const SpatialPlantState& {
    if (!after) after = plant.state();
    return *after;
  };
  Progress progress(s.simulation.duration_s, opt.quiet);
  SpatialMetrics metrics;
  SaturationCounts saturation;
  // The state at every control tick (as the planar run samples it), a row every telemetry_every_ticks of them; the
  // law's tick on the same state, its torques held until the next.
  const long n_steps = std::lround(s.simulation.duration_s / s.simulation.step_s);
  const long control_every = std::lround(1.0 / (s.controller.manipulator_rate_hz * s.simulation.step_s));
  const long spacecraft_every = std::lround(1.0 / (s.controller.spacecraft_rate_hz * s.simulation.step_s));
  long tick = 0;
  const double dt = s.simulation.step_s;
  for (long k = 0; k < n_steps; ++k) {
    outputs::throwIfInterrupted(plant.time_s());
    if (k % control_every == 0) {
      st = stateNow();
      metrics.observe(st);
      saturation.observe(st);
      if (loop) {
        loop->tick(st, k % spacecraft_every == 0, plant);
        reach->observe(st, loop->command, loop->joint_pd ? &loop->joint_pd->targets().q_d : nullptr);
      }
      if (state_log && s.outputs.log_ticks) state_log->tick(st);
      if (tick++ % s.outputs.telemetry_every_ticks == 0) {
        fillRow();
        csv.row(telemetry.values());
        frames->record(telemetry.values());
        if (state_log) state_log->row(telemetry.values());
        ++rows_logged;
      }
    }
    // The state before the step is kept only when a frame falls inside it (interpolation needs both ends).
    if (clock.inStep(k, dt)) previous = stateNow();
    plant.step();
    after.reset();
    clock.due(previous, plant.time_s(), stateNow, emitFrame);
    progress.update(plant.time_s());
  }
  st = stateNow();
  metrics.observe(st);
  if (reach) reach->observe(st, loop->command, nullptr);
  progress.finish();
  csv.close();
  frames->finish();
  if (state_log) state_log->close();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  JsonObject summary;
  addRunIdentity(summary, {s, s.controller.law, effective_yaml, n_steps, wall_s, rendering, rendering ? clock.next() : 0});
  writeSpatialSummary(summary, s, st, metrics, reach, saturation, loop.has_value());
  outputs::writeTextFile(out.staging() / "summary.json", summary.dump());
  outputs::throwIfInterrupted(plant.time_s());
  out.commit();
  return RunResult{out.final(), n_steps, rendering ? clock.next() : 0L, wall_s};
}

}  // namespace ccsim::sim
