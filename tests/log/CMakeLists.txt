# log.h5: the writer and reader through the module, and files crafted with HDF5 itself.
ccsim_add_test(log_tests SOURCES log_test.cpp LIBS ccsim_log PkgConfig::HDF5)
