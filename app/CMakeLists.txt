add_executable(ccsim main.cpp failure.cpp cmd_render.cpp cmd_sweep.cpp cmd_compare.cpp)
target_link_libraries(ccsim PRIVATE ccsim_sim ccsim_replay ccsim_inspect ccsim_campaign ccsim_compare)
ccsim_warnings(ccsim)
