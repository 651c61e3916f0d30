// One control tick of the task-space laws: model update, reduced dynamics, law, allocation.
// Counts heap allocations per tick (tests/support/allocation_counter.cpp replaces operator new in this program).
// Run: build/bench/ccsim_control_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "ccsim/control/task_core.hpp"
#include "ccsim/control/task_law.hpp"
#include "ccsim/estimation/estimator.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/load.hpp"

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
  const long before = ccsim::test::heapAllocations();
  for (auto _ : state) {
    r.t_s += 1e-3;
    controller->update(r, true, cmd);
    benchmark::DoNotOptimize(cmd.joint_torque_Nm.data());
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(ccsim::test::heapAllocations() - before) / static_cast<double>(ticks > 0 ? ticks : 1);
}
BENCHMARK_CAPTURE(BM_ControlTick, ccc_planar, "ccc");

// One ccc_robust tick under fig5b's sensors: the estimator (model dynamics, nine filters, the joint rates) and the
// law in contact (reduced dynamics, the contact law, the allocation with the averaged wheel hold). part: "estimator",
// "law" or "both" (the control tick docs/benchmarks.md measures against its target).
void BM_CaptureTick(benchmark::State& state, const char* part) {
  using namespace ccsim;
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml").scenario;
  auto controller = control::makeController(s);
  auto estimator = estimation::makeEstimator(s);
  ports::SensorReadings r, est;
  r.base_position_m = {0.01, -0.02};
  r.base_angle_rad = 0.001;
  r.base_velocity_mps = {0.001, 0.002};
  r.base_rate_radps = 0.0005;
  r.wheel_rate_radps = {1.0};
  r.joint_angle_rad = {0.68, -1.41, 0.73};
  r.joint_rate_radps = {0.01, -0.02, 0.03};
  r.ee_position_m = {0.0, 0.9};
  r.ee_angle_rad = M_PI / 2;
  r.target_position_m = {0, 1.0895};
  r.contact_force_W_N = {0.0, 1.0};  // in contact
  r.contact_force_N = 1.0;
  r.t_s = 11.0;  // past the path: the contact law
  ports::ActuatorCommand cmd;
  const std::string which(part);
  for (int i = 0; i < 3; ++i) {  // warm-up: sizes every buffer, starts the filters, enters contact
    r.t_s += 1e-3;
    estimator->update(r, cmd, i == 0, est);
    controller->update(est, i == 0, cmd);
  }
  long ticks = 0;
  const long before = ccsim::test::heapAllocations();
  for (auto _ : state) {
    r.t_s += 1e-3;
    const bool sc = ticks % 100 == 0;
    if (which != "law") estimator->update(r, cmd, sc, est);
    if (which != "estimator") controller->update(est, sc, cmd);
    benchmark::DoNotOptimize(cmd.joint_torque_Nm.data());
    benchmark::DoNotOptimize(est.joint_rate_radps.data());
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(ccsim::test::heapAllocations() - before) / static_cast<double>(ticks > 0 ? ticks : 1);
}
BENCHMARK_CAPTURE(BM_CaptureTick, estimator_and_law, "both");
BENCHMARK_CAPTURE(BM_CaptureTick, estimator_only, "estimator");
BENCHMARK_CAPTURE(BM_CaptureTick, law_only, "law");
BENCHMARK_CAPTURE(BM_ControlTick, mbpd_planar, "mbpd");

// The spatial 7-joint arm with four wheels in a pyramid of scenarios/tests/spatial_7joint.yaml; the 6-joint
// system is the same without its last link.
ccsim::model::Description spatialSystem(int n_joints) {
  auto d = ccsim::model::describe(
      ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/spatial_7joint.yaml").scenario.system);
  d.links.resize(static_cast<std::size_t>(n_joints));
  return d;
}

// One spatial CCC control tick: model update (computeReduced at the measured state), z and ż, the core law
// (eqs. 38–45) and the minimum-norm allocation (eq. 51), in contact (force feedback, F_des, compensation).
void BM_SpatialControlTick(benchmark::State& state, int n_joints) {
  using namespace ccsim;
  const model::Model m = model::Model::build(spatialSystem(n_joints));
  model::Data d(m);
  control::TaskCore core(m);
  model::State s;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  s.v_WB = Eigen::Vector3d(0.002, -0.001, 0.0015);
  s.omega_W = Eigen::Vector3d(0.01, -0.02, 0.015);
  s.q_rw = Eigen::VectorXd::LinSpaced(4, 0.1, 0.7);
  s.qd_rw = Eigen::VectorXd::LinSpaced(4, -0.5, 1.0);
  s.q = Eigen::VectorXd::LinSpaced(n_joints, 0.4, -0.6);
  s.qd = Eigen::VectorXd::LinSpaced(n_joints, 0.04, -0.03);
  const int nc = m.nControlled(), nt = m.nTask();
  Eigen::VectorXd v_q(m.nv()), z(nc), z_dot(nc), z_d(nc), z_d_dot = Eigen::VectorXd::Zero(nc),
      z_d_ddot = Eigen::VectorXd::Zero(nc), F(nt), F_des(nt);
  model::computeReduced(m, d, s);
  v_q << s.v_WB, s.omega_W, s.qd_rw, s.qd;
  control::measuredTaskCoordinates(m, d, v_q, z, z_dot);
  z_d = z.array() + 0.01;
  F << 0, 0.3, 0, 0, 0, 0.01;
  F_des << 0, 0.5, 0, 0, 0, 0;
  const control::ImpedanceGains att = control::pdGains(1, 0.6), ee = control::contactGains(1, 7.5, 1e6, 100, 2);
  auto tick = [&] {
    model::computeReduced(m, d, s);
    v_q << s.v_WB, s.omega_W, s.qd_rw, s.qd;
    control::measuredTaskCoordinates(m, d, v_q, z, z_dot);
    core.law(d, z, z_dot, z_d, z_d_dot, z_d_ddot, att, ee, F, F_des, true, control::ForceCompensation::Cancel);
    core.allocate(d, true);
  };
  tick();  // warm-up
  long ticks = 0;
  const long before = ccsim::test::heapAllocations();
  for (auto _ : state) {
    s.q(0) += 1e-9;  // a new measured state each tick
    tick();
    benchmark::DoNotOptimize(core.qC().data());
    ++ticks;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(ccsim::test::heapAllocations() - before) / static_cast<double>(ticks > 0 ? ticks : 1);
}
BENCHMARK_CAPTURE(BM_SpatialControlTick, ccc_spatial_7joint_4wheel, 7);
BENCHMARK_CAPTURE(BM_SpatialControlTick, ccc_spatial_6joint_4wheel, 6);

}  // namespace

BENCHMARK_MAIN();
