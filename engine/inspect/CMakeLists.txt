# ccsim inspect: the controller model's M_q, c_q, J_e and reduced dynamics at a state, as JSON (needs neither the
# plant nor the renderer; the fuzz targets link it).
add_library(ccsim_inspect STATIC src/inspect.cpp)
target_include_directories(ccsim_inspect PUBLIC include)
target_link_libraries(ccsim_inspect PUBLIC ccsim_scenario PRIVATE ccsim_model)
ccsim_warnings(ccsim_inspect)
