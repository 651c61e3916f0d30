// Benchmarks of the plant: one Bullet step of the paper's chaser + target (the floor under every run).
// Run: build/bench/ccsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/load.hpp"

namespace {

const ccsim::scenario::Scenario& paperSystem() {
  static const auto loaded =
      ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml");
  return loaded.scenario;
}

void BM_PlantStep(benchmark::State& state) {
  ccsim::plant::Plant plant(paperSystem());
  ccsim::ports::ActuatorCommand cmd;
  cmd.wheel_torque_Nm = {0.001};
  cmd.joint_torque_Nm = {0.01, -0.01, 0.005};
  plant.setCommand(cmd);
  for (auto _ : state) {
    plant.step();
    benchmark::DoNotOptimize(plant.state().angular_momentum_z_Nms);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * paperSystem().simulation.step_s,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStep);

}  // namespace

BENCHMARK_MAIN();
