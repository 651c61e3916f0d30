# End-to-end tests drive the real ccsim executable, as a user would.
ccsim_add_test(app_tests
  SOURCES cli_test.cpp inspect_test.cpp failure_test.cpp compare_cli_test.cpp run_name_test.cpp fig8_cli_test.cpp
          spatial_run_test.cpp spatial_replay_test.cpp
  LIBS ccsim_render ccsim_plant ccsim_model ccsim_scenario ccsim_json ccsim_log ccsim_replay PkgConfig::PNG)
add_dependencies(app_tests ccsim)
target_compile_definitions(app_tests PRIVATE CCSIM_EXE="$<TARGET_FILE:ccsim>")

# The smoke suite shares three runs between its tests: one CTest entry, one process.
add_executable(smoke_tests smoke_test.cpp)
ccsim_warnings(smoke_tests)
target_link_libraries(smoke_tests PRIVATE ccsim_render ccsim_test_support GTest::gtest_main)
target_compile_definitions(smoke_tests PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}" CCSIM_EXE="$<TARGET_FILE:ccsim>")
add_dependencies(smoke_tests ccsim)
add_test(NAME smoke COMMAND smoke_tests)
set_tests_properties(smoke PROPERTIES LABELS fast TIMEOUT 300)

# Cases end to end through the real executable: the slow suite (CI runs it too).
function(ccsim_add_case_test name source)
  add_executable(${name} ${source})
  ccsim_warnings(${name})
  target_link_libraries(${name} PRIVATE ccsim_scenario ccsim_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}" CCSIM_EXE="$<TARGET_FILE:ccsim>")
  add_dependencies(${name} ccsim)
  gtest_discover_tests(${name} PROPERTIES LABELS slow TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endfunction()
ccsim_add_case_test(paper_cases_tests paper_cases_test.cpp)      # the paper's cases
ccsim_add_case_test(capture_cases_tests capture_cases_test.cpp)  # the capture cases
ccsim_add_case_test(moving_capture_tests moving_capture_test.cpp)  # the capture of a moving target
ccsim_add_case_test(touch_detection_tests touch_detection_test.cpp)  # the contact threshold from the F/T noise
ccsim_add_case_test(spatial_cases_tests spatial_cases_test.cpp)  # the spatial cases whole

# `ccsim render` end to end: two 1.5 s runs shared by the tests and their re-renders, one CTest entry, one process.
add_executable(render_cli_tests render_cli_test.cpp)
ccsim_warnings(render_cli_tests)
target_link_libraries(render_cli_tests PRIVATE ccsim_render ccsim_test_support PkgConfig::HDF5 GTest::gtest_main)
target_compile_definitions(render_cli_tests PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}" CCSIM_EXE="$<TARGET_FILE:ccsim>")
add_dependencies(render_cli_tests ccsim)
add_test(NAME render_cli COMMAND render_cli_tests)
set_tests_properties(render_cli PROPERTIES LABELS fast TIMEOUT 300)

# `ccsim sweep` end to end with a few very short runs (sweep_tests: fast; sweep_campaign_tests: shards and SIGINT,
# slow). They read the campaign's files with engine/campaign's JSON.
ccsim_add_test(sweep_tests
  SOURCES sweep_test.cpp
  LIBS ccsim_campaign)
add_dependencies(sweep_tests ccsim)
target_compile_definitions(sweep_tests PRIVATE CCSIM_EXE="$<TARGET_FILE:ccsim>")
ccsim_add_test(sweep_campaign_tests
  SOURCES sweep_campaign_test.cpp
  LIBS ccsim_campaign
  LABELS slow)
add_dependencies(sweep_campaign_tests ccsim)
target_compile_definitions(sweep_campaign_tests PRIVATE CCSIM_EXE="$<TARGET_FILE:ccsim>")
