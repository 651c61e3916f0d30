# Renderer, overlay, PNG and video tests. They need no GPU: OSMesa/llvmpipe renders on the CPU.
ccsim_add_test(render_tests
  SOURCES
    render_context_test.cpp
    render_scene_test.cpp
    render_errors_test.cpp
    image_io_test.cpp
    video_writer_test.cpp
    plot_render_test.cpp
    mesh_materials_test.cpp
    render_test_support.cpp
  LIBS ccsim_render ccsim_compare)
