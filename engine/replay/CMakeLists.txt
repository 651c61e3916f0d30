# A finished run filmed again from its log.h5 (ccsim render), and several runs side by side (ccsim montage).
add_library(ccsim_replay STATIC src/replay.cpp src/montage.cpp)
target_include_directories(ccsim_replay PUBLIC include)
target_link_libraries(ccsim_replay PUBLIC ccsim_scenario ccsim_log PRIVATE ccsim_sim ccsim_scene ccsim_outputs)
ccsim_warnings(ccsim_replay)
