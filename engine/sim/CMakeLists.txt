add_library(ccsim_sim STATIC
  src/output_dir.cpp
  src/telemetry.cpp
  src/json.cpp
  src/progress.cpp
  src/scene_builder.cpp
  src/camera.cpp
  src/plots.cpp
  src/frame_sink.cpp
  src/runner.cpp
  src/inspect.cpp)
target_include_directories(ccsim_sim PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ccsim_sim PUBLIC ccsim_model ccsim_scenario ccsim_plant ccsim_sensors ccsim_control ccsim_render)
ccsim_warnings(ccsim_sim)
