# Monte-Carlo campaigns (`ccsim sweep`): campaign files, dispersion sampling, criteria, statistics, results, merge,
# SVG plots and the process pool that runs the ccsim executable once per run (docs/campaigns.md).
add_library(ccsim_campaign STATIC
  src/sampling.cpp
  src/criteria.cpp
  src/stats.cpp
  src/campaign.cpp src/campaign_keys.cpp src/campaign_reader.cpp
  src/pool.cpp
  src/results.cpp
  src/svg.cpp
  src/sweep.cpp
  src/merge.cpp)
target_include_directories(ccsim_campaign PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ccsim_campaign PUBLIC ccsim_scenario ccsim_outputs ccsim_log ccsim_json PRIVATE ccsim_plot)
ccsim_warnings(ccsim_campaign)
