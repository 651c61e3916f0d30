# Replays the fuzzer's kept reproducers (corpus/) in the normal build.
# inspect.cpp is compiled in (as in the fuzz targets), so the test needs neither the renderer nor the plant.
ccsim_add_test(fuzz_replay_test SOURCES replay_test.cpp ${CCSIM_SOURCE_DIR}/engine/sim/src/inspect.cpp
  LIBS ccsim_model ccsim_scenario)
target_include_directories(fuzz_replay_test PRIVATE ${CCSIM_SOURCE_DIR}/engine/sim/include)

# The libFuzzer targets themselves: only in the clang build of scripts/fuzz.sh (-DCCSIM_FUZZ=ON), which compiles
# everything with -fsanitize=fuzzer-no-link,address,undefined. inspect.cpp is compiled in directly, so that the
# targets need only the scenario and model libraries (not the renderer side of ccsim_sim).
option(CCSIM_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
if(CCSIM_FUZZ)
  # C++17 with a prelude for the fuzzed libraries and the targets: see cxx17_prelude.hpp.
  set(prelude -include ${CMAKE_CURRENT_SOURCE_DIR}/cxx17_prelude.hpp)
  foreach(lib ccsim_scenario ccsim_model)
    set_property(TARGET ${lib} PROPERTY CXX_STANDARD 17)
    target_compile_options(${lib} PRIVATE ${prelude})
  endforeach()
  foreach(t scenario_fuzz inspect_fuzz)
    add_executable(${t} ${t}.cpp ${CCSIM_SOURCE_DIR}/engine/sim/src/inspect.cpp)
    target_include_directories(${t} PRIVATE ${CCSIM_SOURCE_DIR}/engine/sim/include)
    target_link_libraries(${t} PRIVATE ccsim_model ccsim_scenario)
    target_compile_definitions(${t} PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}")
    set_property(TARGET ${t} PROPERTY CXX_STANDARD 17)
    target_compile_options(${t} PRIVATE ${prelude})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
