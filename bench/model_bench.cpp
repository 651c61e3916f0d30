// One computeReduced call (kinematics, M_q, c_q, J_e, J̇_e v and the reduced Euler-angle form) for the
// planar Table I system and for a 7-joint spatial arm on a base with 4 wheels. Targets for the whole control
// tick: ≤ 5 µs planar, ≤ 30 µs spatial.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim::model;

namespace {

// The systems come from the scenario files users see: the paper's Table I system and the spatial 7-joint arm
// with four wheels in a pyramid (scenarios/tests/spatial_7joint.yaml).
Description fromScenario(const char* rel) {
  return describe(ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + rel).scenario.system);
}
Description tableOne() { return fromScenario("/scenarios/demo/approach_joint_pd.yaml"); }
Description spatialArm7() { return fromScenario("/scenarios/tests/spatial_7joint.yaml"); }

State stateFor(const Model& m) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  auto vec = [&](int n) {
    Eigen::VectorXd v(n);
    for (int k = 0; k < n; ++k) v(k) = u(rng);
    return v;
  };
  s.q_rw = vec(m.nWheels());
  s.qd_rw = vec(m.nWheels());
  s.q = vec(m.nJoints());
  s.qd = vec(m.nJoints());
  if (m.dimension() == Dimension::Planar) {
    return State::planar(0.1, 0.2, 0.3, 0.01, 0.02, 0.03, s.q_rw, s.qd_rw, s.q, s.qd);
  }
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  s.v_WB = Eigen::Vector3d(0.01, 0.02, -0.01);
  s.omega_W = Eigen::Vector3d(0.02, -0.01, 0.03);
  return s;
}

void run(benchmark::State& st, const Description& desc) {
  const Model m = Model::build(desc);
  Data d(m);
  const State s = stateFor(m);
  for (auto _ : st) {
    computeReduced(m, d, s);
    benchmark::DoNotOptimize(d.M_bar_star.data());
    benchmark::ClobberMemory();
  }
}

void BM_ComputeReducedPlanarTableOne(benchmark::State& st) { run(st, tableOne()); }
void BM_ComputeReducedSpatial7Joints4Wheels(benchmark::State& st) { run(st, spatialArm7()); }
void BM_ComputeDynamicsSpatial7Joints4Wheels(benchmark::State& st) {
  const Model m = Model::build(spatialArm7());
  Data d(m);
  const State s = stateFor(m);
  for (auto _ : st) {
    computeDynamics(m, d, s);
    benchmark::DoNotOptimize(d.M_q.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_ComputeReducedPlanarTableOne)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ComputeReducedSpatial7Joints4Wheels)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ComputeDynamicsSpatial7Joints4Wheels)->Unit(benchmark::kMicrosecond);

// A stand-alone executable by default; define CCSIM_MODEL_BENCH_NO_MAIN when compiling this file into an
// executable that already has a benchmark main (e.g. next to plant_bench.cpp).
#ifndef CCSIM_MODEL_BENCH_NO_MAIN
BENCHMARK_MAIN();
#endif
