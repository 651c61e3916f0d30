#pragma once
// Counts heap allocations: linking allocation_counter.cpp into a program replaces the global operator new
// there (tests/model/allocation_test.cpp, bench/control_bench.cpp). Compare two readings around the code.

namespace ccsim::test {

long heapAllocations();  // operator new calls so far, in this process

}  // namespace ccsim::test
