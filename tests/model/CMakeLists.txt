ccsim_add_test(model_tests
  SOURCES model_test.cpp reduced_test.cpp conservation_test.cpp allocation_test.cpp payload_test.cpp
  LIBS ccsim_model ccsim_allocation_counter)
