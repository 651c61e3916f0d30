# The run loop's own parts: the settling metric and summary.json's builder.
ccsim_add_test(sim_tests
  SOURCES settling_test.cpp summary_json_test.cpp
  LIBS ccsim_sim)
