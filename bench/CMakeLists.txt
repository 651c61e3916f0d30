find_package(benchmark REQUIRED)
add_executable(ccsim_bench plant_bench.cpp)
target_link_libraries(ccsim_bench PRIVATE ccsim_plant ccsim_scenario benchmark::benchmark)
target_compile_definitions(ccsim_bench PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}")
ccsim_warnings(ccsim_bench)

# Rendering benchmark (docs/benchmarks.md, "Rendering"): a plain executable that prints a table.
add_executable(ccsim_render_bench render_bench.cpp)
target_link_libraries(ccsim_render_bench PRIVATE ccsim_sim ccsim_scene ccsim_figures ccsim_render ccsim_scenario)
target_compile_definitions(ccsim_render_bench PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}"
  CCSIM_EXE="$<TARGET_FILE:ccsim>")
add_dependencies(ccsim_render_bench ccsim)
ccsim_warnings(ccsim_render_bench)

add_executable(ccsim_model_bench model_bench.cpp)
target_link_libraries(ccsim_model_bench PRIVATE ccsim_model ccsim_scenario benchmark::benchmark)
target_compile_definitions(ccsim_model_bench PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}")
ccsim_warnings(ccsim_model_bench)

add_executable(ccsim_control_bench control_bench.cpp moving_capture_bench.cpp spatial_bench.cpp)
target_link_libraries(ccsim_control_bench PRIVATE ccsim_control ccsim_estimation ccsim_plant ccsim_sensors ccsim_scenario
  ccsim_allocation_counter benchmark::benchmark)
target_compile_definitions(ccsim_control_bench PRIVATE CCSIM_SOURCE_DIR="${CCSIM_SOURCE_DIR}")
ccsim_warnings(ccsim_control_bench)
