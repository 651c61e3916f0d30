// computeDynamics / computeReduced allocate nothing once Data exists: the global operator new is replaced in
// this test executable and counts calls while a window is open.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "model_fixtures.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace ccsim::model;
using namespace ccsim::model::test;

TEST(ModelAllocation, ComputeReducedAllocatesNothingAfterWarmUp) {
  for (const auto& desc : {tableOne(), spatialArm(6), spatialArm(7)}) {
    const Model m = Model::build(desc);
    Data d(m);
    std::mt19937 rng(59);
    std::vector<State> states;
    for (int k = 0; k < 10; ++k) states.push_back(randomState(m, rng));
    computeReduced(m, d, states[0]);  // warm-up
    computeReducedViaCartesian(m, d, states[0]);
    g_allocations = 0;
    g_counting = true;
    for (const auto& s : states) {
      computeDynamics(m, d, s);
      computeReduced(m, d, s);
      computeReducedViaCartesian(m, d, s);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "nv = " << m.nv();
  }
}
