find_package(GTest REQUIRED)
include(GoogleTest)

# ccsim_add_test(NAME SOURCES... LIBS ... [LABELS ...])
# One executable per subsystem; every TEST becomes its own CTest entry.
function(ccsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  ccsim_warnings(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} ccsim_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CCSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}"
    CCSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS fast)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# ccsim_test_support and ccsim_allocation_counter: tests/support (added by the top-level CMakeLists.txt, the
# benchmarks use the counter too).

add_subdirectory(json)
add_subdirectory(scenario)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(plant)
add_subdirectory(sensors)
add_subdirectory(outputs)
add_subdirectory(scene)
add_subdirectory(plot)
add_subdirectory(figures)
add_subdirectory(estimation)
add_subdirectory(render)
add_subdirectory(log)
add_subdirectory(sim)
add_subdirectory(campaign)
add_subdirectory(compare)
add_subdirectory(app)
add_subdirectory(fuzz)
