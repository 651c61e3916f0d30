ccsim_add_test(scenario_tests
  SOURCES tree_test.cpp compose_test.cpp validation_test.cpp load_test.cpp hardening_test.cpp text_test.cpp urdf_test.cpp
  LIBS ccsim_scenario ccsim_model)  # the model for Eigen: urdf_test's independent rotations
