add_library(ccsim_scenario STATIC
  src/tree.cpp
  src/compose.cpp
  src/schema_table.cpp src/schema_system.cpp
  src/validate.cpp
  src/build.cpp src/build_system.cpp src/build_controller.cpp src/build_outputs.cpp src/build_checks.cpp src/urdf.cpp src/load.cpp src/upgrade.cpp
  src/files.cpp
  src/names.cpp src/text.cpp)
target_include_directories(ccsim_scenario PUBLIC include PRIVATE src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ccsim_scenario PRIVATE PkgConfig::YAMLCPP PkgConfig::URDFDOM)
ccsim_warnings(ccsim_scenario)
