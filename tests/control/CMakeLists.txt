ccsim_add_test(control_tests
  SOURCES gains_test.cpp multirate_test.cpp ccc_model_plant_test.cpp capture_model_plant_test.cpp
          spatial_task_core_test.cpp spatial_task_law_test.cpp spatial_joint_pd_test.cpp rendezvous_test.cpp
          supervisor_test.cpp
  LIBS ccsim_control)
