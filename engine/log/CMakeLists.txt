# log.h5, the state log of a run (docs/outputs.md). HDF5 is in a module loaded on first use (run_log.hpp).
add_library(ccsim_log_hdf5 MODULE src/hdf5_writer.cpp src/hdf5_reader.cpp src/sha256.cpp)
target_include_directories(ccsim_log_hdf5 PRIVATE include)
target_link_libraries(ccsim_log_hdf5 PRIVATE ccsim_plant PkgConfig::HDF5)
set_target_properties(ccsim_log_hdf5 PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ccsim_warnings(ccsim_log_hdf5)

# The process that writes a run's log (writer_main.cpp), so that libhdf5 is mapped there and not in the run.
add_executable(ccsim_log_writer src/writer_main.cpp src/loader.cpp src/sha256.cpp)
set_target_properties(ccsim_log_writer PROPERTIES OUTPUT_NAME ccsim-log-writer)
target_include_directories(ccsim_log_writer PRIVATE include)
target_link_libraries(ccsim_log_writer PRIVATE ccsim_plant ccsim_modules)
target_compile_definitions(ccsim_log_writer PRIVATE CCSIM_LOG_MODULE="$<TARGET_FILE:ccsim_log_hdf5>")
add_dependencies(ccsim_log_writer ccsim_log_hdf5)
ccsim_warnings(ccsim_log_writer)

add_library(ccsim_log STATIC src/loader.cpp src/process_writer.cpp src/process_reader.cpp src/sha256.cpp)
target_include_directories(ccsim_log PUBLIC include)
target_link_libraries(ccsim_log PUBLIC ccsim_plant PRIVATE ccsim_outputs ccsim_modules Threads::Threads)
target_compile_definitions(ccsim_log PRIVATE CCSIM_LOG_MODULE="$<TARGET_FILE:ccsim_log_hdf5>"
                                            CCSIM_LOG_WRITER="$<TARGET_FILE:ccsim_log_writer>")
add_dependencies(ccsim_log ccsim_log_hdf5 ccsim_log_writer)
ccsim_warnings(ccsim_log)
