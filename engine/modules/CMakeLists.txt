# Loading ccsim's shared modules by path (header only).
add_library(ccsim_modules INTERFACE)
target_include_directories(ccsim_modules INTERFACE include)
target_link_libraries(ccsim_modules INTERFACE ${CMAKE_DL_LIBS})
