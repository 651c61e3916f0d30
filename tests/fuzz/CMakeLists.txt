# Replays the fuzzer's kept reproducers (corpus/) in the normal build.
# ccsim_inspect needs neither the renderer nor the plant.
ccsim_add_test(fuzz_replay_test SOURCES replay_test.cpp LIBS ccsim_inspect ccsim_model ccsim_scenario ccsim_json ccsim_render)

# The libFuzzer targets themselves: only in the clang build of scripts/fuzz.sh (-DCCSIM_FUZZ=ON), which compiles
# everything with -fsanitize=fuzzer-no-link,address,undefined. The scenario and inspect targets need the scenario,
# model and inspect libraries; the json and png targets the json and render libraries.
option(CCSIM_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
if(CCSIM_FUZZ)
  # C++17 with a prelude for the fuzzed libraries and the targets: see cxx17_prelude.hpp.
  set(prelude -include ${CMAKE_CURRENT_SOURCE_DIR}/cxx17_prelude.hpp)
  foreach(lib ccsim_scenario ccsim_model ccsim_inspect)
    set_property(TARGET ${lib} PROPERTY CXX_STANDARD 17)
    target_compile_options(${lib} PRIVATE ${prelude})
  endforeach()
  foreach(t scenario_fuzz inspect_fuzz)
    add_executable(${t} ${t}.cpp)
    target_link_libraries(${t} PRIVATE ccsim_inspect ccsim_model ccsim_scenario)
    target_compile_definitions(${t} PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}")
    set_property(TARGET ${t} PROPERTY CXX_STANDARD 17)
    target_compile_options(${t} PRIVATE ${prelude})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # The readers of ccsim's own outputs: C++20 (no scenario headers).
  add_executable(json_fuzz json_fuzz.cpp)
  target_link_libraries(json_fuzz PRIVATE ccsim_json ccsim_render)
  add_executable(png_fuzz png_fuzz.cpp)
  target_link_libraries(png_fuzz PRIVATE ccsim_json ccsim_render)
  foreach(t json_fuzz png_fuzz)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
