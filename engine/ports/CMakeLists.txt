# The contract types where plant, sensors and controller meet (header-only, no dependencies).
add_library(ccsim_ports INTERFACE)
target_include_directories(ccsim_ports INTERFACE include)
