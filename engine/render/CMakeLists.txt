# ccsim_render: offscreen OpenGL renderer (OSMesa), ImGui overlay, PNG and H.264/MP4 writers.

# Debian's libimgui.a ships an OpenGL3 backend built against imgl3w, a GLX-based loader that fails
# under OSMesa. We compile the backend's source ourselves with a custom loader (plain GL prototypes,
# resolved by libOSMesa) and link it before -limgui so our copy wins.
set(CCSIM_IMGUI_GL3_SOURCE "/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp"
    CACHE FILEPATH "Dear ImGui OpenGL3 backend source compiled into ccsim_render")
if(NOT EXISTS "${CCSIM_IMGUI_GL3_SOURCE}")
  message(FATAL_ERROR "ccsim_render needs the Dear ImGui OpenGL3 backend source at "
    "${CCSIM_IMGUI_GL3_SOURCE} (Debian package libimgui-dev); set CCSIM_IMGUI_GL3_SOURCE to its path")
endif()

# Third-party code: built without our warning flags, with the GL prototypes force-included.
add_library(ccsim_imgui_gl3 OBJECT "${CCSIM_IMGUI_GL3_SOURCE}")
target_compile_definitions(ccsim_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_include_directories(ccsim_imgui_gl3 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src /usr/include/imgui/backends)
target_compile_options(ccsim_imgui_gl3 PRIVATE -include ccsim_imgui_gl_loader.h -w)
target_link_libraries(ccsim_imgui_gl3 PRIVATE PkgConfig::IMGUI)
set_target_properties(ccsim_imgui_gl3 PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ccsim_render STATIC
  src/gl_context.cpp
  src/osmesa_context.cpp
  src/shader.cpp
  src/mesh_cache.cpp
  src/overlay.cpp
  src/plot_draw.cpp
  src/renderer.cpp src/frame.cpp src/post.cpp src/strip_geometry.cpp
  src/image_io.cpp
  src/video_writer.cpp src/video_reader.cpp
  $<TARGET_OBJECTS:ccsim_imgui_gl3>)
add_library(ccsim::render ALIAS ccsim_render)
target_include_directories(ccsim_render
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src /usr/include/imgui/backends)
ccsim_warnings(ccsim_render)
# Our objects come first on the link line, then -limgui -lstb; libOSMesa exports the GL entry points
# itself: never link -lGL (glvnd's stubs would silently swallow every call).
target_link_libraries(ccsim_render
  PUBLIC ccsim_plot
  PRIVATE PkgConfig::OSMESA PkgConfig::ASSIMP PkgConfig::IMGUI PkgConfig::LIBAV PkgConfig::PNG Threads::Threads)
