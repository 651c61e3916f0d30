# The controller library: never includes Bullet or GL.
add_library(ccsim_control STATIC src/trajectory.cpp src/gains.cpp src/joint_pd.cpp src/task_law.cpp
  src/allocation.cpp src/task_core.cpp src/capture_law.cpp src/capture_rendezvous.cpp src/fixture.cpp src/rendezvous.cpp
  src/supervisor.cpp src/spatial_task_law.cpp src/spatial_joint_pd.cpp)
target_include_directories(ccsim_control PUBLIC include)
target_link_libraries(ccsim_control PUBLIC ccsim_ports ccsim_scenario ccsim_model Eigen3::Eigen)
ccsim_warnings(ccsim_control)
