# End-to-end tests drive the real ccsim executable, as a user would.
ccsim_add_test(app_tests
  SOURCES cli_test.cpp smoke_test.cpp
  LIBS ccsim_render)
add_dependencies(app_tests ccsim)
target_compile_definitions(app_tests PRIVATE CCSIM_EXE="$<TARGET_FILE:ccsim>")
