# mmale: the multi-material ALE project. The top level only adds the parts:
# libvof and libmixture are CMake projects of their own.
cmake_minimum_required(VERSION 3.25)
project(mmale VERSION 0.1.0 LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(MMALE_BUILD_TESTS "Build the unit tests and consumer tests" ON)
option(MMALE_BUILD_BENCHMARKS "Build the Catch2 micro-benchmarks" ON)
option(MMALE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; preset fuzz)" OFF)

add_subdirectory(libvof)
add_subdirectory(libmixture)
add_subdirectory(solver)

if(MMALE_BUILD_TESTS OR MMALE_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MMALE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
