# ccsim_compare: run-vs-run comparison for users' CI (`ccsim compare`, `ccsim imgdiff`) and the golden-image metric
# the render tests use. Telemetry, summary, tolerances, reports and the image metric are plain C++ linked into ccsim;
# PNG and video decoding live in the ccsim_compare_media module, loaded with dlopen on first use (like ccsim_frames),
# so that ccsim itself never maps libpng or FFmpeg (docs/architecture.md).
add_library(ccsim_compare STATIC
  src/image_metric.cpp
  src/tolerances.cpp
  src/telemetry_compare.cpp
  src/summary_compare.cpp
  src/media_compare.cpp
  src/media_loader.cpp
  src/run_compare.cpp
  src/report.cpp)
target_include_directories(ccsim_compare PUBLIC include ${CMAKE_BINARY_DIR}/generated)
# ccsim_render for its Image type only (header); ccsim_scenario for the YAML tree with file:line:col origins.
target_link_libraries(ccsim_compare PUBLIC ccsim_render ccsim_json PRIVATE ccsim_scenario ccsim_outputs ccsim_modules)
ccsim_warnings(ccsim_compare)

# PNG reading/writing (libpng, through ccsim_render) and video decoding (libavformat, libavcodec, libswscale).
add_library(ccsim_compare_media MODULE src/media_module.cpp)
target_include_directories(ccsim_compare_media PRIVATE include)
target_link_libraries(ccsim_compare_media PRIVATE ccsim_render ccsim_json)
set_target_properties(ccsim_compare_media PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ccsim_warnings(ccsim_compare_media)
add_dependencies(ccsim_compare ccsim_compare_media)
target_compile_definitions(ccsim_compare PRIVATE CCSIM_COMPARE_MEDIA_MODULE="$<TARGET_FILE:ccsim_compare_media>")
