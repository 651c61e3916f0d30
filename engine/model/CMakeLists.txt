# The controller's rigid-body model (paper Sec. II): Eigen only, never Bullet or GL.
add_library(ccsim_model STATIC
  src/model.cpp src/state.cpp src/data.cpp src/kinematics.cpp src/dynamics.cpp src/reduced.cpp src/momentum.cpp
  src/from_scenario.cpp src/payload.cpp)
target_include_directories(ccsim_model PUBLIC include PRIVATE src)
target_link_libraries(ccsim_model PUBLIC Eigen3::Eigen ccsim_scenario)
ccsim_warnings(ccsim_model)
