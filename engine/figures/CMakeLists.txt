# The figures of a run from its telemetry: the plots' data (force, errors, torques), and their vector forms (SVG,
# PDF) beside the raster ones the renderer draws.
add_library(ccsim_figures STATIC src/plots.cpp src/vector_figure.cpp src/plot_svg.cpp src/plot_pdf.cpp src/truetype.cpp)
target_include_directories(ccsim_figures PUBLIC include ${CMAKE_BINARY_DIR}/generated)
find_package(ZLIB REQUIRED)
target_link_libraries(ccsim_figures PUBLIC ccsim_scenario ccsim_plot PRIVATE ZLIB::ZLIB)
ccsim_warnings(ccsim_figures)
