# The scene from the state, the cameras, Fig. 8's layout and the realistic look's meshes (GL-free).
ccsim_add_test(scene_tests
  SOURCES camera_test.cpp fig8_layout_test.cpp spacecraft_look_test.cpp spatial_scene_test.cpp
  LIBS ccsim_scene ccsim_plant Eigen3::Eigen)
