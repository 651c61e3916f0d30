// One computeReduced call (kinematics, M_q, c_q, J_e, J̇_e v and the reduced Euler-angle form) for the
// planar Table I system and for a 7-joint spatial arm on a base with 4 wheels. Targets for the whole control
// tick: ≤ 5 µs planar, ≤ 30 µs spatial. Links against ccsim_model and benchmark::benchmark only.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"

using namespace ccsim::model;

namespace {

// The paper's Table I system (the same numbers as scenarios/paper/system.yaml), built without the scenario
// loader so that the benchmark needs no files.
Description tableOne() {
  ccsim::scenario::System s;
  s.base.mass_kg = 19.7;
  s.base.inertia_kgm2 = 0.616;
  s.wheels.push_back({0.01, 0.0, 0.0});
  s.arm.mount_m = {0, 0.16};
  s.arm.links = {{0.23, 0.028, 0.185, 0.185, 0.04}, {0.38, 0.018, 0.143, 0.143, 0.04}, {1.15, 0.007, 0.129, 0.144, 0.04}};
  return describe(s);
}

Description spatialArm7() {
  Description d;
  d.dimension = Dimension::Spatial;
  d.base.mass_kg = 100;
  d.base.inertia_kgm2 = Eigen::Vector3d(10, 12, 9).asDiagonal();
  const double beta = std::acos(1 / std::sqrt(3.0));
  for (int k = 0; k < 4; ++k) {
    const double az = M_PI / 4 + k * M_PI / 2;
    WheelDescription w;
    w.axis_B = Eigen::Vector3d(std::sin(beta) * std::cos(az), std::sin(beta) * std::sin(az), std::cos(beta));
    w.position_B = Eigen::Vector3d(0.3 * std::cos(az), 0.3 * std::sin(az), -0.2);
    w.mass_kg = 1;
    w.spin_inertia_kgm2 = 0.02;
    w.transverse_inertia_kgm2 = 0.011;
    d.wheels.push_back(w);
  }
  for (int i = 0; i < 7; ++i) {
    LinkDescription l;
    l.joint_position_parent_m = i == 0 ? Eigen::Vector3d(0.1, 0.05, 0.6) : Eigen::Vector3d(0, 0, 0.3);
    l.joint_rotation_parent = Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitX()).toRotationMatrix();
    l.axis = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    l.inertia.mass_kg = 2;
    l.inertia.com_m = Eigen::Vector3d(0.01, 0, 0.15);
    l.inertia.inertia_kgm2 = Eigen::Vector3d(0.02, 0.02, 0.005).asDiagonal();
    d.links.push_back(l);
  }
  d.ee_position_last_m = Eigen::Vector3d(0, 0, 0.25);
  return d;
}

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
