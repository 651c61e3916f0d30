// computeDynamics / computeReduced allocate nothing once Data exists: the global operator new is replaced in
// this test executable (tests/support/allocation_counter.cpp) and counted around the calls.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "model_fixtures.hpp"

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
    const long before = ccsim::test::heapAllocations();
    for (const auto& s : states) {
      computeDynamics(m, d, s);
      computeReduced(m, d, s);
      computeReducedViaCartesian(m, d, s);
    }
    EXPECT_EQ(ccsim::test::heapAllocations() - before, 0) << "nv = " << m.nv();
  }
}
