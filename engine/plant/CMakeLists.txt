add_library(ccsim_plant STATIC src/plant.cpp src/plant_build.cpp src/panel.cpp src/contact.cpp src/step.cpp
  src/readout.cpp src/state_interpolation.cpp src/gripper.cpp src/actuators.cpp src/brakes.cpp
  src/from_scenario.cpp src/spatial_plant.cpp src/spatial_contact.cpp src/spatial_readout.cpp src/spatial_panel.cpp
  src/spatial_truss.cpp src/bullet_mass_matrix.cpp)
target_include_directories(ccsim_plant PUBLIC include)
target_link_libraries(ccsim_plant PUBLIC ccsim_ports ccsim_scenario PRIVATE PkgConfig::BULLET Eigen3::Eigen)
ccsim_warnings(ccsim_plant)
