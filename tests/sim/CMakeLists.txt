ccsim_add_test(sim_tests
  SOURCES output_dir_test.cpp output_dir_failure_test.cpp json_test.cpp render_outputs_test.cpp
          spacecraft_look_test.cpp
          plot_vector_test.cpp fig8_layout_test.cpp settling_test.cpp
  LIBS ccsim_sim ccsim_scene ccsim_figures ccsim_outputs)
