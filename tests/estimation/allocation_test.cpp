// (f) Estimator::update allocates nothing once warmed up: the global operator new is replaced in this executable
// (tests/support/allocation_counter.cpp, as tests/model/allocation_test.cpp) and counted around the updates. The
// readings are made before counting; `out` is reused, as the runner does.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "ccsim/estimation/estimator.hpp"
#include "estimation_fixtures.hpp"

using namespace ccsim;

TEST(EstimatorAllocation, UpdateAllocatesNothingAfterTheFirstCalls) {
  for (const char* file : {"fig5a_ccc_ideal.yaml", "fig5b_ccc_nonideal.yaml"}) {
    const scenario::Scenario s = estimation::test::paperScenario(file);
    const std::vector<estimation::test::Tick> truth = estimation::test::ModelTruth(s, true).run(300);
    const long sc_every = std::lround(s.controller.manipulator_rate_hz / s.controller.spacecraft_rate_hz);
    estimation::Estimator est(s);
    ports::SensorReadings out;
    const std::size_t warm = 3;
    for (std::size_t k = 0; k < warm; ++k) est.update(truth[k].exact, truth[k].applied, true, out);
    const long before = test::heapAllocations();
    for (std::size_t k = warm; k < truth.size(); ++k)
      est.update(truth[k].exact, truth[k].applied, static_cast<long>(k) % sc_every == 0, out);
    EXPECT_EQ(test::heapAllocations() - before, 0) << file;
  }
}
