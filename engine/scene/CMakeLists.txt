# What a frame shows, built from the state: the scene (bodies, meshes, the look), the cameras, the Fig. 8 layout
# (render types, no drawing).
add_library(ccsim_scene STATIC src/scene_builder.cpp src/camera.cpp src/fig8_layout.cpp src/spatial_scene.cpp)
target_include_directories(ccsim_scene PUBLIC include)
target_link_libraries(ccsim_scene PUBLIC ccsim_scenario ccsim_plant ccsim_render PRIVATE ccsim_model Eigen3::Eigen)
ccsim_warnings(ccsim_scene)
