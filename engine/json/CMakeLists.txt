# The JSON value, parser and writer behind summary.json (sim), compare's JSON report and the campaign's files
# (docs/architecture.md). No dependencies.
add_library(ccsim_json STATIC src/json.cpp)
target_include_directories(ccsim_json PUBLIC include)
ccsim_warnings(ccsim_json)
