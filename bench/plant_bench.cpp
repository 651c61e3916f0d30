// Benchmarks of the plant: one Bullet step of the paper's chaser + target (the floor under every run).
// Run: build/bench/ccsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

namespace {

const ccsim::scenario::Scenario& load(const std::string& relative, const std::string& override_text = "") {
  static std::map<std::string, ccsim::scenario::LoadedScenario> cache;
  const std::string key = relative + "|" + override_text;
  auto it = cache.find(key);
  if (it == cache.end()) {
    std::vector<ccsim::scenario::Override> overrides;
    if (!override_text.empty()) overrides.push_back({override_text});
    it = cache.emplace(key, ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/" + relative, overrides))
             .first;
  }
  return it->second.scenario;
}

// The rigid paper system (panel and slosh off: the ideal cases) and fig5b's (panel and slosh on).
const ccsim::scenario::Scenario& rigidSystem() { return load("scenarios/demo/approach_joint_pd.yaml"); }
const ccsim::scenario::Scenario& panelSystem() { return load("scenarios/paper/fig5b_ccc_nonideal.yaml"); }
const ccsim::scenario::Scenario& panel20System() {
  return load("scenarios/paper/fig5b_ccc_nonideal.yaml", "system.panel.bays=20");
}

// `full_state`: also read the whole true state every step (what the runner does only at control ticks).
// `through_world`: step the rigid plant with btMultiBodyDynamicsWorld::stepSimulation (the bare Bullet world)
// instead of the Featherstone routines directly (bit-identical; tests/plant/plant_test.cpp).
void stepLoop(benchmark::State& state, const ccsim::scenario::Scenario& sc, bool full_state, bool through_world = false) {
  ccsim::plant::Plant plant(ccsim::plant::describe(sc), ccsim::plant::PlantOptions{.step_through_world = through_world});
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
void BM_PlantStepThroughWorld(benchmark::State& state) { stepLoop(state, rigidSystem(), false, true); }
void BM_PlantStepWithFullState(benchmark::State& state) { stepLoop(state, rigidSystem(), true); }
void BM_PlantStepPanelSlosh(benchmark::State& state) { stepLoop(state, panelSystem(), false); }
void BM_PlantStepPanel20BaysSlosh(benchmark::State& state) { stepLoop(state, panel20System(), false); }
// The capture scenario's plant once the gripper holds (robust_nonideal: panel, slosh, the grasp constraint, stepped
// through the deformable world): the floor of a capture run after its grasp. The arm starts at the demo's joint goal
// with the target's face at its tip; the close command at the first step holds after closing_time_s.
void BM_PlantStepPanelSloshHolding(benchmark::State& state) {
  using namespace ccsim;
  scenario::Scenario sc = load("scenarios/capture/robust_nonideal.yaml");
  sc.system.arm.initial_angles_rad = {39.588 * M_PI / 180, -95.12 * M_PI / 180, 55.532 * M_PI / 180};
  {
    const plant::Plant probe(plant::describe(sc));
    const auto& ee = probe.state().ee.position_m;
    sc.system.target.position_m = {ee[0] - sc.system.target.contact_point_m[0], ee[1] - sc.system.target.contact_point_m[1]};
  }
  plant::Plant plant(plant::describe(sc));
  ports::ActuatorCommand cmd;
  cmd.wheel_torque_Nm.assign(sc.system.wheels.size(), 0.001);
  cmd.joint_torque_Nm.assign(sc.system.arm.links.size(), 0.0);
  cmd.joint_torque_Nm[0] = 0.01;
  cmd.gripper_close = true;
  plant.setCommand(cmd);
  const long closing = std::lround(sc.system.gripper.closing_time_s / sc.simulation.step_s) + 2;
  for (long k = 0; k < closing; ++k) plant.step();
  if (plant.state().gripper_state != 2) {
    state.SkipWithError("the gripper does not hold");
    return;
  }
  for (auto _ : state) {
    plant.step();
    benchmark::DoNotOptimize(plant.contactForce_N());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sc.simulation.step_s, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PlantStep);
BENCHMARK(BM_PlantStepThroughWorld);
BENCHMARK(BM_PlantStepWithFullState);
BENCHMARK(BM_PlantStepPanelSlosh);
BENCHMARK(BM_PlantStepPanel20BaysSlosh);
BENCHMARK(BM_PlantStepPanelSloshHolding);

}  // namespace

BENCHMARK_MAIN();
