# Output directories written under a temporary name and renamed into place when complete, the text files in them,
# and the interruption (SIGINT, SIGTERM, SIGHUP) that removes what is half written (docs/outputs.md).
add_library(ccsim_outputs STATIC src/output_dir.cpp)
target_include_directories(ccsim_outputs PUBLIC include)
target_link_libraries(ccsim_outputs PUBLIC ccsim_scenario)
ccsim_warnings(ccsim_outputs)
