add_library(ccsim_sensors STATIC src/sensors.cpp src/spatial_sensors.cpp)
target_include_directories(ccsim_sensors PUBLIC include)
target_link_libraries(ccsim_sensors PUBLIC ccsim_ports ccsim_scenario ccsim_plant)
ccsim_warnings(ccsim_sensors)
