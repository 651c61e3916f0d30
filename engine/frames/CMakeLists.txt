# The renderer side of a run's frames, loaded by FrameSink (engine/sim) with dlopen when a run renders, so that runs
# without frames and the other commands never load OSMesa (and its LLVM), FFmpeg or assimp: ~0.12 s and ~70 MiB a
# process here (docs/render.md). It implements engine/sim's frame_backend.hpp, the one header it takes from there.
# Its static dependencies are compiled position-independent (top-level CMakeLists.txt).
add_library(ccsim_frames MODULE src/frame_drawer.cpp src/drawer.cpp src/fig8.cpp src/montage_draw.cpp)
target_include_directories(ccsim_frames PRIVATE ${CCSIM_SOURCE_DIR}/engine/sim/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ccsim_frames PRIVATE ccsim_scene ccsim_figures)
set_target_properties(ccsim_frames PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ccsim_warnings(ccsim_frames)
