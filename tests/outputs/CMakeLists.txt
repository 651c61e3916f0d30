# Staged output directories (rename into place, interruption, failures on the way).
ccsim_add_test(outputs_tests
  SOURCES output_dir_test.cpp output_dir_failure_test.cpp
  LIBS ccsim_outputs)
