# The plots' data (telemetry store, panels, Fig. 8's times) and the vector figures (SVG, PDF).
find_package(ZLIB REQUIRED)
ccsim_add_test(figures_tests
  SOURCES plots_test.cpp plot_vector_test.cpp
  LIBS ccsim_figures ZLIB::ZLIB)
