ccsim_add_test(plant_tests
  SOURCES plant_test.cpp contact_test.cpp slosh_test.cpp panel_test.cpp mass_matrix_test.cpp spring_force_test.cpp
          gripper_test.cpp actuators_test.cpp brakes_test.cpp
          description_test.cpp spatial_plant_test.cpp spatial_dynamics_test.cpp spatial_slosh_test.cpp spatial_drives_test.cpp
          spatial_interpolation_test.cpp spatial_truss_test.cpp spatial_panel_test.cpp spatial_brakes_test.cpp
  LIBS ccsim_plant ccsim_model)
# spring_force_test.cpp checks an internal unit of the plant (engine/plant/src) against Bullet's own.
target_include_directories(plant_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/plant/src)
target_link_libraries(plant_tests PRIVATE PkgConfig::BULLET)

# The paper's panel at its own 0.043 Hz: minutes of simulated time, so labelled slow.
ccsim_add_test(plant_slow_tests
  SOURCES panel_slow_test.cpp
  LIBS ccsim_plant
  LABELS slow)

# The spatial plant over a minute of torque-free motion, down to a 10 µs step.
ccsim_add_test(plant_spatial_slow_tests
  SOURCES spatial_slow_test.cpp
  LIBS ccsim_plant ccsim_model
  LABELS slow)
