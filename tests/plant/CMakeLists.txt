ccsim_add_test(plant_tests
  SOURCES plant_test.cpp contact_test.cpp
  LIBS ccsim_plant)
