// Benchmarks of the plant: one Bullet step of the paper's chaser + target (the floor under every run).
// Run: build/bench/ccsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/load.hpp"

namespace {

const ccsim::scenario::Scenario& load(const char* relative) {
  static std::map<std::string, ccsim::scenario::LoadedScenario> cache;
  auto it = cache.find(relative);
  if (it == cache.end())
    it = cache.emplace(relative, ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/" + relative)).first;
  return it->second.scenario;
}

// The rigid paper system (panel and slosh off: the ideal cases) and fig5b's (panel and slosh on).
const ccsim::scenario::Scenario& rigidSystem() { return load("scenarios/demo/approach_joint_pd.yaml"); }
const ccsim::scenario::Scenario& panelSystem() { return load("scenarios/paper/fig5b_ccc_nonideal.yaml"); }

// `full_state`: also read the whole true state every step (what the runner does only at control ticks).
void stepLoop(benchmark::State& state, const ccsim::scenario::Scenario& sc, bool full_state) {
  ccsim::plant::Plant plant(sc);
  ccsim::ports::ActuatorCommand cmd;
  cmd.wheel_torque_Nm.assign(sc.system.wheels.size(), 0.001);
  cmd.joint_torque_Nm.assign(sc.system.arm.links.size(), 0.0);
  cmd.joint_torque_Nm[0] = 0.01;
  plant.setCommand(cmd);
  for (auto _ : state) {
    plant.step();
    if (full_state) {
      benchmark::DoNotOptimize(plant.state().angular_momentum_z_Nms);
    } else {
      benchmark::DoNotOptimize(plant.contactForce_N());
    }
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sc.simulation.step_s, benchmark::Counter::kIsRate);
}

void BM_PlantStep(benchmark::State& state) { stepLoop(state, rigidSystem(), false); }
void BM_PlantStepWithFullState(benchmark::State& state) { stepLoop(state, rigidSystem(), true); }
void BM_PlantStepPanelSlosh(benchmark::State& state) { stepLoop(state, panelSystem(), false); }
BENCHMARK(BM_PlantStep);
BENCHMARK(BM_PlantStepWithFullState);
BENCHMARK(BM_PlantStepPanelSlosh);

}  // namespace

BENCHMARK_MAIN();
