cmake_minimum_required(VERSION 3.25)
project(edem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A static library's objects compile without waiting for the libraries it links (static
# libraries link nothing): the build runs its heavy units side by side from the start
# instead of library by library (the sanitizer build in CI waited minutes on that order).
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

option(EDEM_FUZZ "Build only the libFuzzer target on the scene parser (clang; preset fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(EDEM_FUZZ)
  add_subdirectory(solver)
  add_subdirectory(tests/fuzz)
  return()
endif()
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(solver)

# Studies and throughput benchmarks (Google Benchmark, when found).
find_package(benchmark QUIET)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
