# Replays the fuzzer's kept reproducers (corpus/) in the normal build.
ccsim_add_test(fuzz_replay_test SOURCES replay_test.cpp
  LIBS ccsim_inspect ccsim_campaign ccsim_compare ccsim_replay ccsim_log ccsim_model ccsim_scenario ccsim_json
       ccsim_render)

# The libFuzzer targets themselves: only in the clang build of scripts/fuzz.sh (-DCCSIM_FUZZ=ON), which compiles
# everything with -fsanitize=fuzzer-no-link,address,undefined. One source per kind of path, compiled once a target:
# path_fuzz.cpp for the scenario paths (fuzz_paths.hpp), reader_fuzz.cpp for the readers (fuzz_readers.hpp).
option(CCSIM_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
if(CCSIM_FUZZ)
  function(ccsim_fuzz_target name source run)
    add_executable(${name}_fuzz ${source})
    target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
    target_compile_definitions(${name}_fuzz PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}" CCSIM_FUZZ_RUN=${run}
                                                    CCSIM_FUZZ_NAME="${name}_fuzz")
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endfunction()
  ccsim_fuzz_target(scenario path_fuzz.cpp runScenario ccsim_inspect ccsim_campaign ccsim_scenario)
  ccsim_fuzz_target(inspect path_fuzz.cpp runInspect ccsim_inspect ccsim_campaign ccsim_scenario)
  ccsim_fuzz_target(campaign path_fuzz.cpp runCampaign ccsim_inspect ccsim_campaign ccsim_scenario)
  ccsim_fuzz_target(urdf path_fuzz.cpp runUrdf ccsim_inspect ccsim_campaign ccsim_scenario)
  set(readers ccsim_compare ccsim_replay ccsim_log ccsim_json ccsim_render)
  ccsim_fuzz_target(json reader_fuzz.cpp runJson ${readers})
  ccsim_fuzz_target(png reader_fuzz.cpp runPng ${readers})
  ccsim_fuzz_target(telemetry reader_fuzz.cpp runTelemetry ${readers})
  ccsim_fuzz_target(tolerances reader_fuzz.cpp runTolerances ${readers})
  ccsim_fuzz_target(log reader_fuzz.cpp runLog ${readers})
endif()
