ccsim_add_test(sensors_tests
  SOURCES sensors_test.cpp spatial_sensors_test.cpp
  LIBS ccsim_sensors Eigen3::Eigen)
