# engine/compare: tolerances, telemetry, summary, the image metric, images and videos through the media module,
# run directories and reports. Inputs are built in each test, so the right answer is known.
ccsim_add_test(compare_tests
  SOURCES
    tolerances_test.cpp
    telemetry_compare_test.cpp
    summary_compare_test.cpp
    media_compare_test.cpp
    run_compare_test.cpp
  LIBS ccsim_compare ccsim_render)
