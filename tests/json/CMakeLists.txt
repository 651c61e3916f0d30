# engine/json: the value, the writer's options and the parser's rejections.
ccsim_add_test(json_tests
  SOURCES json_test.cpp
  LIBS ccsim_json)
