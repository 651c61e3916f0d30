# log.h5, the state log of a run (docs/outputs.md). HDF5 is in a module loaded on first use (run_log.hpp).
add_library(ccsim_log_hdf5 MODULE src/hdf5_log.cpp src/sha256.cpp)
target_include_directories(ccsim_log_hdf5 PRIVATE include)
target_link_libraries(ccsim_log_hdf5 PRIVATE ccsim_plant PkgConfig::HDF5)
set_target_properties(ccsim_log_hdf5 PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ccsim_warnings(ccsim_log_hdf5)

add_library(ccsim_log STATIC src/loader.cpp src/async_writer.cpp src/sha256.cpp)
target_include_directories(ccsim_log PUBLIC include)
target_link_libraries(ccsim_log PUBLIC ccsim_plant PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(ccsim_log PRIVATE CCSIM_LOG_MODULE="$<TARGET_FILE:ccsim_log_hdf5>")
add_dependencies(ccsim_log ccsim_log_hdf5)
ccsim_warnings(ccsim_log)
