ccsim_add_test(estimation_tests
  SOURCES axis_filter_test.cpp estimator_test.cpp target_attitude_filter_test.cpp spatial_payload_test.cpp
  LIBS ccsim_estimation ccsim_model ccsim_scenario)
# Its own executable: it replaces the global operator new (tests/support/allocation_counter.cpp).
ccsim_add_test(estimation_allocation_tests
  SOURCES allocation_test.cpp
  LIBS ccsim_estimation ccsim_model ccsim_scenario ccsim_allocation_counter)
