# What the tests and the benchmarks share. The allocation counter replaces the global operator new in the program
# it is linked into (an object library: its objects go into that program whole, never picked from an archive).
add_library(ccsim_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(ccsim_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ccsim_warnings(ccsim_allocation_counter)

if(CCSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # Test helpers (test_support.hpp) and the header-only fixtures (model_readings.hpp).
  add_library(ccsim_test_support STATIC test_support.cpp)
  target_include_directories(ccsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ccsim_test_support PUBLIC GTest::gtest)
  ccsim_warnings(ccsim_test_support)
endif()
