ccsim_add_test(plant_tests
  SOURCES plant_test.cpp contact_test.cpp slosh_test.cpp panel_test.cpp mass_matrix_test.cpp
  LIBS ccsim_plant ccsim_model)

# The paper's panel at its own 0.043 Hz: minutes of simulated time, so labelled slow.
ccsim_add_test(plant_slow_tests
  SOURCES panel_slow_test.cpp
  LIBS ccsim_plant
  LABELS slow)
