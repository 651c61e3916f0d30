// One control tick of the task-space laws: model update, reduced dynamics, law, allocation.
// Counts heap allocations per tick (global operator new is replaced in this program).
// Run: build/bench/ccsim_control_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "ccsim/control/task_law.hpp"
#include "ccsim/scenario/load.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

void BM_ControlTick(benchmark::State& state, const char* law) {
  const auto s = ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml",
                                               {{std::string("controller.law=") + law}})
                     .scenario;
  auto controller = ccsim::control::makeController(s);
  ccsim::ports::SensorReadings r;
  r.base_position_m = {0.01, -0.02};
  r.base_angle_rad = 0.001;
  r.base_velocity_mps = {0.001, 0.002};
  r.base_rate_radps = 0.0005;
  r.wheel_rate_radps = {1.0};
  r.joint_angle_rad = s.system.arm.initial_angles_rad;
  r.joint_rate_radps = {0.01, -0.02, 0.03};
  r.ee_position_m = {0.55, 0.41};
  r.ee_angle_rad = 95 * M_PI / 180;
  r.target_position_m = {0, 1.0895};
  r.contact_force_W_N = {0.0, 0.3};  // in contact: the full CCC path (blending, F_des, compensation)
  r.contact_force_N = 0.3;
  ccsim::ports::ActuatorCommand cmd;
  controller->update(r, true, cmd);  // warm-up: sizes every buffer
  long ticks = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    r.t_s += 1e-3;
    controller->update(r, true, cmd);
    benchmark::DoNotOptimize(cmd.joint_torque_Nm.data());
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(ticks > 0 ? ticks : 1);
}
BENCHMARK_CAPTURE(BM_ControlTick, ccc_planar, "ccc");
BENCHMARK_CAPTURE(BM_ControlTick, mbpd_planar, "mbpd");

}  // namespace

BENCHMARK_MAIN();
