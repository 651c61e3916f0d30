# The run loop: the scenario's plant, sensors, estimator and controller stepped at their rates, telemetry, the
# metrics and summary.json, progress, and the frames handed to the renderer module (engine/frames) through FrameSink.
add_library(ccsim_sim STATIC
  src/telemetry.cpp
  src/summary_json.cpp
  src/progress.cpp
  src/frame_sink.cpp
  src/runner.cpp
  src/spatial_run.cpp
  src/telemetry_row.cpp
  src/run_metrics.cpp
  src/run_summary.cpp
  src/run_files.cpp
  src/settling.cpp)
target_include_directories(ccsim_sim PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ccsim_sim PUBLIC ccsim_model ccsim_scenario ccsim_plant ccsim_sensors ccsim_estimation ccsim_control
                      ccsim_log ccsim_json ccsim_outputs PRIVATE ccsim_modules)
ccsim_warnings(ccsim_sim)
# Whatever links ccsim_sim may render: the module is built first, and FrameSink finds it at its build-tree path.
add_dependencies(ccsim_sim ccsim_frames)
target_compile_definitions(ccsim_sim PRIVATE CCSIM_FRAMES_MODULE="$<TARGET_FILE:ccsim_frames>")
