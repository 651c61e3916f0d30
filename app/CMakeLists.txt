add_executable(ccsim main.cpp cmd_render.cpp)
target_link_libraries(ccsim PRIVATE ccsim_sim)
ccsim_warnings(ccsim)
