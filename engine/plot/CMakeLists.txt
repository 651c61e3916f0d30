# The GL-free description of a 2-D plot (panels, series, themes), the data window and the tick rule every figure uses and the text of
# SVG documents: below the renderer (which draws the panels), the vector figures and the campaign's plots.
add_library(ccsim_plot STATIC src/ticks.cpp src/window.cpp src/svg_text.cpp)
target_include_directories(ccsim_plot PUBLIC include)
ccsim_warnings(ccsim_plot)
