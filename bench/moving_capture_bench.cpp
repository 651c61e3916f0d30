// One control tick of ccc_robust with the rendezvous and the supervisor, with the estimator, on a moving target
// (scenarios/capture/moving_nonideal.yaml: fig5b's conditions, 2 mm/s towards the chaser, 2 deg/s), in each of the
// supervisor's phases. Part of ccsim_control_bench (tests/support/allocation_counter.cpp
// replaces operator new in this program).
//
// The readings that put the controller in a phase are the real ones: the scenario is run once, closed loop, through
// the plant and the sensors exactly as the runner does (engine/sim/src/runner.cpp: sample at each 1 kHz tick, the
// estimator, the law, the command; plant steps; the wrist switch fed after each step), and every tick's readings are
// recorded. Each repetition then builds a fresh estimator and controller and replays the recorded readings open loop
// (untimed) up to the first tick of the phase; the controller is deterministic, so its commands match the closed
// loop's bit for bit (checked on every replayed tick; the benchmark fails otherwise). Then kWindowTicks ticks are
// timed: the phase's first tick (its entry) and the ticks after it, all in that phase in the recording (checked).
// Run: build/bench/ccsim_control_bench --benchmark_filter=BM_MovingCaptureTick --benchmark_repetitions=20
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "ccsim/control/controller.hpp"
#include "ccsim/control/supervisor.hpp"
#include "ccsim/estimation/estimator.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/sensors/sensors.hpp"

namespace {

using namespace ccsim;

// Ticks timed per repetition: 0.4 s of control. The contact phase lasts the 0.5 s capture window.
constexpr long kWindowTicks = 400;
// The closed loop is recorded to here: past the grasp (15.19 s in docs/control.md's measurement).
constexpr double kRecordTo_s = 15.5;

struct Recording {
  scenario::Scenario s;
  ports::SensorReadings initial_estimate;      // the runner's estimate before the first tick
  std::vector<ports::SensorReadings> readings;  // the sensors' output, each tick
  std::vector<char> spacecraft;                 // the tick is a spacecraft tick
  std::vector<int> phase;                       // controller->targets().phase after the tick
  std::vector<ports::ActuatorCommand> command;  // the controller's command after the tick
  double sensor_allocs_per_tick = 0;            // Sensors::sample's heap allocations, ticks after the first 100
};

bool sameCommand(const ports::ActuatorCommand& a, const ports::ActuatorCommand& b) {
  return a.wheel_torque_Nm == b.wheel_torque_Nm && a.joint_torque_Nm == b.joint_torque_Nm &&
         a.gripper_close == b.gripper_close && a.brake_joints == b.brake_joints;
}

// The closed loop of moving_nonideal with `override` (a `--set`, or none), recorded once per override.
const Recording& recording(const std::string& override) {
  static std::map<std::string, std::unique_ptr<Recording>> cache;
  auto& slot = cache[override];
  if (slot) return *slot;
  slot = [&] {
    auto r = std::make_unique<Recording>();
    std::vector<scenario::Override> o;
    if (!override.empty()) o.push_back({override});
    r->s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/moving_nonideal.yaml", o).scenario;
    const scenario::Scenario& s = r->s;
    plant::Plant plant(plant::describe(s));
    sensors::Sensors sensors(s);
    auto controller = control::makeController(s);
    auto estimator = estimation::makeEstimator(s);
    ports::SensorReadings readings, estimate;
    ports::ActuatorCommand command;
    sensors::Sensors::exact(plant.state(), readings);
    command.wheel_torque_Nm.assign(s.system.wheels.size(), 0.0);
    command.joint_torque_Nm.assign(s.system.arm.links.size(), 0.0);
    estimate = readings;
    r->initial_estimate = estimate;
    const double dt = s.simulation.step_s;
    const long n_steps = std::lround(kRecordTo_s / dt);
    const long ctrl_every = std::lround(1.0 / (s.controller.manipulator_rate_hz * dt));
    const long sc_every = std::lround(1.0 / (s.controller.spacecraft_rate_hz * dt));
    long sensor_allocs = 0, counted = 0;
    for (long k = 0; k < n_steps; ++k) {
      if (k % ctrl_every == 0) {
        const plant::PlantState& st = plant.state();
        const bool sc = k % sc_every == 0;
        const long before = test::heapAllocations();
        sensors.sample(st, sc, readings);
        if (r->readings.size() >= 100) {
          sensor_allocs += test::heapAllocations() - before;
          ++counted;
        }
        estimator->update(readings, command, sc, estimate);
        controller->update(estimate, sc, command);
        plant.setCommand(command);
        r->readings.push_back(readings);
        r->spacecraft.push_back(sc);
        r->phase.push_back(controller->targets().phase);
        r->command.push_back(command);
      }
      plant.step();
      sensors.observeContactStep(plant.contactForce_N());
    }
    r->sensor_allocs_per_tick = static_cast<double>(sensor_allocs) / static_cast<double>(counted > 0 ? counted : 1);
    return r;
  }();
  return *slot;
}

// The first tick of `phase` at or after `from`; -1 if the recording never enters it.
long firstTickOf(const Recording& rec, int phase, long from) {
  for (long i = from; i < static_cast<long>(rec.phase.size()); ++i)
    if (rec.phase[static_cast<std::size_t>(i)] == phase) return i;
  return -1;
}

// phase: the supervisor's code (control::CapturePhase). from: skip the ticks before it (the approach begins at t = 0;
// its first ticks start the filters and size the buffers). override: the scenario's `--set` (the waiting phase needs
// a target turning out of reach: 10 deg/s, where the law sizes an approach against the reach and the wheel every tick).
void BM_MovingCaptureTick(benchmark::State& state, control::CapturePhase phase, long from,
                          const std::string& override = "") {
  // Everything before the loop and after it is untimed (Google Benchmark times the loop only).
  const Recording& rec = recording(override);
  const int code = static_cast<int>(phase);
  const long a = firstTickOf(rec, code, from), b = a + kWindowTicks;
  if (a < 0 || b > static_cast<long>(rec.phase.size())) {
    state.SkipWithError("the recording has no such phase, or not for the whole window");
    return;
  }
  for (long i = a; i < b; ++i)
    if (rec.phase[static_cast<std::size_t>(i)] != code) {
      state.SkipWithError("the phase does not last the window in the recording");
      return;
    }
  const auto& s = rec.s;
  auto controller = control::makeController(s);
  auto estimator = estimation::makeEstimator(s);
  ports::SensorReadings est = rec.initial_estimate;
  ports::ActuatorCommand cmd;
  cmd.wheel_torque_Nm.assign(s.system.wheels.size(), 0.0);
  cmd.joint_torque_Nm.assign(s.system.arm.links.size(), 0.0);
  auto tick = [&](long i) {
    const auto k = static_cast<std::size_t>(i);
    estimator->update(rec.readings[k], cmd, rec.spacecraft[k] != 0, est);
    controller->update(est, rec.spacecraft[k] != 0, cmd);
  };
  for (long i = 0; i < a; ++i) {  // the replay to the phase: the closed loop's commands, bit for bit
    tick(i);
    if (!sameCommand(cmd, rec.command[static_cast<std::size_t>(i)])) {
      state.SkipWithError("the replay departs from the closed loop");
      return;
    }
  }
  long i = a;
  const long before = test::heapAllocations();
  for (auto _ : state) {
    tick(i++);
    benchmark::DoNotOptimize(cmd.joint_torque_Nm.data());
  }
  const long allocs = test::heapAllocations() - before;
  const auto last = static_cast<std::size_t>(i - 1);
  if (!sameCommand(cmd, rec.command[last]) || controller->targets().phase != code) {
    state.SkipWithError("the timed ticks departed from the closed loop");
    return;
  }
  state.counters["allocs_per_tick"] = static_cast<double>(allocs) / static_cast<double>(i - a);
  state.counters["allocs"] = static_cast<double>(allocs);
  state.counters["t_start_s"] = rec.readings[static_cast<std::size_t>(a)].t_s;
  state.counters["sensor_allocs_per_tick"] = rec.sensor_allocs_per_tick;
}
BENCHMARK_CAPTURE(BM_MovingCaptureTick, approach, ccsim::control::CapturePhase::Approach, 100)->Iterations(kWindowTicks);
BENCHMARK_CAPTURE(BM_MovingCaptureTick, stand_off, ccsim::control::CapturePhase::StandOff, 0)->Iterations(kWindowTicks);
BENCHMARK_CAPTURE(BM_MovingCaptureTick, final_approach, ccsim::control::CapturePhase::FinalApproach, 0)
    ->Iterations(kWindowTicks);
BENCHMARK_CAPTURE(BM_MovingCaptureTick, contact, ccsim::control::CapturePhase::Contact, 0)->Iterations(kWindowTicks);
BENCHMARK_CAPTURE(BM_MovingCaptureTick, waiting, ccsim::control::CapturePhase::Waiting, 0,
                  std::string("system.target.angular_velocity_dps=10"))
    ->Iterations(kWindowTicks);

}  // namespace
