# State estimation between the sensors and the control law: never includes Bullet or GL, never sees the plant.
add_library(ccsim_estimation STATIC src/axis_filter.cpp src/estimator.cpp src/spatial_estimator.cpp
  src/target_attitude_filter.cpp)
target_include_directories(ccsim_estimation PUBLIC include)
target_link_libraries(ccsim_estimation PUBLIC ccsim_ports ccsim_scenario ccsim_model Eigen3::Eigen)
ccsim_warnings(ccsim_estimation)
