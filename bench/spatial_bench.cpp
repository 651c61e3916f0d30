// The spatial loop's parts (docs/benchmarks.md, "Spatial"): one step of the spatial plant (SPART's 7-DoF chaser with
// its four wheels and a free target beside the EE, the contact queried every step; the 7-joint chaser with slosh,
// with and without the panel), the true state read out (what the
// run does at each control tick), and one control tick (the spatial sensors' sample and the spatial MBPD), with the
// heap allocations per tick. Part of ccsim_control_bench (tests/support/allocation_counter.cpp replaces operator new).
// Run: build/bench/ccsim_control_bench --benchmark_filter=Spatial --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"
#include "ccsim/control/spatial_task_law.hpp"
#include "ccsim/estimation/spatial_estimator.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/sensors/spatial_sensors.hpp"

namespace {

// reach_7dof with a target: a 200 kg box 5 cm beyond the EE along its approach axis (not touching: the contact query
// runs and finds the gap).
ccsim::scenario::Scenario reachWithTarget() {
  return ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/reach_7dof.yaml",
                                       {{"system.spatial.target.enabled=true"},
                                        {"system.spatial.target.mass_kg=200"},
                                        {"system.spatial.target.inertia_kgm2=[20, 25, 30, 0, 0, 0]"},
                                        {"system.spatial.target.size_m=[1, 1, 1]"},
                                        {"system.spatial.target.position_m=[4.2, 0.0, 3.5]"}})
      .scenario;
}

void BM_SpatialPlantStep(benchmark::State& state, bool read_state) {
  const auto s = reachWithTarget();
  ccsim::plant::SpatialPlant plant(ccsim::plant::describeSpatial(s));
  plant.setTorques({0.01, -0.01, 0.02, 0.0}, {0.1, -0.1, 0.05, 0.02, -0.02, 0.01, 0.005});
  double sink = 0;
  for (auto _ : state) {
    plant.step();
    if (read_state) sink += plant.state().kinetic_energy_J;
  }
  benchmark::DoNotOptimize(sink);
}
BENCHMARK_CAPTURE(BM_SpatialPlantStep, spart_4wheels_target, false);
BENCHMARK_CAPTURE(BM_SpatialPlantStep, spart_4wheels_target_with_state, true);

// contact_ccc_nonideal's plant (the 7-joint chaser, the free target, slosh), with the paper's panel as the spatial
// truss (10 bays: 44 nodes, 226 members, stepped through the deformable world) and without it (the direct step).
void BM_SpatialPlantStepNonideal(benchmark::State& state, bool panel) {
  const auto s = ccsim::scenario::loadScenario(
                     std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/contact_ccc_nonideal.yaml",
                     {{std::string("system.panel.enabled=") + (panel ? "true" : "false")},
                      {"system.panel.initial_tip_velocity_mps=0.01"}})
                     .scenario;
  ccsim::plant::SpatialPlant plant(ccsim::plant::describeSpatial(s));
  plant.setTorques({0.001, -0.001, 0.002, 0.0}, {0.01, -0.01, 0.005, 0.002, -0.002, 0.001, 0.0005});
  for (auto _ : state) plant.step();
  benchmark::DoNotOptimize(plant.time_s());
}
BENCHMARK_CAPTURE(BM_SpatialPlantStepNonideal, slosh_target, false);
BENCHMARK_CAPTURE(BM_SpatialPlantStepNonideal, panel_slosh_target, true);

// One manipulator tick on a fixed true state (a spacecraft tick every fifth, as reach_7dof's 500/100 Hz): the spatial
// sensors' sample, the spatial estimator's update when `kalman`, the MBPD.
void BM_SpatialMbpdTick(benchmark::State& state, bool kalman) {
  auto s = reachWithTarget();
  if (kalman) s.controller.estimator.type = "kalman";
  const ccsim::plant::SpatialPlant plant(ccsim::plant::describeSpatial(s));
  ccsim::plant::SpatialPlantState truth = plant.state();
  ccsim::sensors::SpatialSensors sensors(s);
  auto estimator = ccsim::estimation::makeSpatialEstimator(s);
  auto law = ccsim::control::makeSpatialController(s);
  ccsim::ports::SpatialSensorReadings r, estimate;
  ccsim::ports::ActuatorCommand cmd;
  auto tick = [&](bool spacecraft_tick) {
    sensors.sample(truth, spacecraft_tick, r);
    if (estimator) estimator->update(r, cmd, estimate);
    law->update(estimator ? estimate : r, spacecraft_tick, cmd);
  };
  tick(true);  // warm-up: sizes every buffer
  tick(false);
  long ticks = 0;
  const long before = ccsim::test::heapAllocations();
  for (auto _ : state) {
    truth.t_s += 2e-3;
    tick(ticks % 5 == 0);
    benchmark::DoNotOptimize(cmd.joint_torque_Nm.data());
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(ccsim::test::heapAllocations() - before) / static_cast<double>(ticks > 0 ? ticks : 1);
}
BENCHMARK_CAPTURE(BM_SpatialMbpdTick, sensors_law, false);
BENCHMARK_CAPTURE(BM_SpatialMbpdTick, sensors_estimator_law, true);

}  // namespace
