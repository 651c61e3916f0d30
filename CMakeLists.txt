cmake_minimum_required(VERSION 3.25)
project(ccsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CCSIM_WERROR "Treat warnings as errors" ON)
option(CCSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CCSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Bit-reproducibility: no FMA contraction, no fast-math (see docs/determinism.md).
add_compile_options(-ffp-contract=off -fno-fast-math)
# The renderer module (engine/frames: ccsim_frames) links the project's static libraries, so they are built
# position-independent; no semantic interposition, so calls inside them still inline as in an executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Warnings for the project's own code only (not for third-party sources).
function(ccsim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    # GCC 12 at -O3 reports false -Wrestrict errors inside std::string's operator+ (GCC bug 105651).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(CCSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

set(CCSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/ccsim/version.hpp @ONLY)

add_subdirectory(engine/ports)
add_subdirectory(engine/json)
add_subdirectory(engine/scenario)
add_subdirectory(engine/model)
add_subdirectory(engine/sensors)
add_subdirectory(engine/estimation)
add_subdirectory(engine/control)
add_subdirectory(engine/plant)
add_subdirectory(engine/render)
add_subdirectory(engine/outputs)
add_subdirectory(engine/log)
add_subdirectory(engine/compare)
add_subdirectory(engine/scene)
add_subdirectory(engine/figures)
add_subdirectory(engine/frames)
add_subdirectory(engine/sim)
add_subdirectory(engine/replay)
add_subdirectory(engine/inspect)
add_subdirectory(engine/campaign)
add_subdirectory(app)

if(CCSIM_BUILD_TESTS OR CCSIM_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(CCSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CCSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
