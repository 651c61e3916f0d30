# engine/plot: the tick rule and the SVG text helpers.
ccsim_add_test(plot_tests
  SOURCES plot_test.cpp
  LIBS ccsim_plot)
