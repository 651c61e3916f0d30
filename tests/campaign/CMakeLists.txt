# Campaigns in-process: sampling, criteria, statistics and campaign files (`ccsim sweep` end to end: tests/app).
ccsim_add_test(campaign_tests
  SOURCES sampling_test.cpp criteria_test.cpp stats_test.cpp campaign_file_test.cpp svg_test.cpp
  LIBS ccsim_campaign)
