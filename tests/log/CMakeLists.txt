# log.h5: the writer and reader through the module, and files crafted with HDF5 itself.
ccsim_add_test(log_tests SOURCES log_test.cpp spatial_log_test.cpp LIBS ccsim_log PkgConfig::HDF5)

# The run's side of the writer process against a fake writer (a script that exits 0 without writing): the same
# process_writer.cpp, CCSIM_LOG_WRITER pointed at the fake.
add_executable(log_writer_contract_tests writer_contract_test.cpp ${CMAKE_SOURCE_DIR}/engine/log/src/process_writer.cpp
  ${CMAKE_SOURCE_DIR}/engine/log/src/sha256.cpp)
ccsim_warnings(log_writer_contract_tests)
target_include_directories(log_writer_contract_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/log/include
  ${CMAKE_SOURCE_DIR}/engine/log/src)
target_link_libraries(log_writer_contract_tests PRIVATE ccsim_plant ccsim_outputs ccsim_test_support Threads::Threads
  GTest::gtest_main)
target_compile_definitions(log_writer_contract_tests PRIVATE
  CCSIM_LOG_WRITER="${CMAKE_CURRENT_SOURCE_DIR}/fake_writers/exit0_without_writing.sh")
gtest_discover_tests(log_writer_contract_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)

# The reading side of the log reader process against a fake reader that is killed by SIGSEGV (as libhdf5 was on a
# crafted file): process_reader.cpp, CCSIM_LOG_WRITER pointed at the fake.
add_executable(log_reader_contract_tests reader_contract_test.cpp ${CMAKE_SOURCE_DIR}/engine/log/src/process_reader.cpp)
ccsim_warnings(log_reader_contract_tests)
target_include_directories(log_reader_contract_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/log/include
  ${CMAKE_SOURCE_DIR}/engine/log/src)
target_link_libraries(log_reader_contract_tests PRIVATE ccsim_plant GTest::gtest_main)
target_compile_definitions(log_reader_contract_tests PRIVATE
  CCSIM_LOG_WRITER="${CMAKE_CURRENT_SOURCE_DIR}/fake_writers/killed_by_segv.sh")
gtest_discover_tests(log_reader_contract_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)
