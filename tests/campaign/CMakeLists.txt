# Campaigns: sampling, criteria, statistics and campaign files (in-process), and `ccsim sweep` end to end through
# the real executable with a few very short runs (sweep_tests: fast; sweep_campaign_tests: shards and SIGINT, slow).
ccsim_add_test(campaign_tests
  SOURCES sampling_test.cpp criteria_test.cpp stats_test.cpp campaign_file_test.cpp
  LIBS ccsim_campaign)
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
