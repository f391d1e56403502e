# The speed/accuracy study (a workflow rule runs it; not a test).
add_executable(edem_accuracy accuracy_study.cpp)
target_link_libraries(edem_accuracy PRIVATE edem_lib)
# The impact measured as the tests measure it (tests/impact.hpp).
target_include_directories(edem_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Throughput benchmarks (Google Benchmark); not tests, never timed in ctest.
if(benchmark_FOUND)
  add_executable(edem_bench bench_settling.cpp)
  target_link_libraries(edem_bench PRIVATE edem_lib benchmark::benchmark)
  target_include_directories(edem_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()

# The choice of lane type, measured (not a test): the 3-D contact law on the project's
# AVX2 lanes and on std::experimental::simd, compiled as the AVX2 unit is.
if(benchmark_FOUND AND EDEM_HAS_AVX2_FLAG AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_executable(edem_lane_types lane_types.cpp)
  target_link_libraries(edem_lane_types PRIVATE edem_model benchmark::benchmark)
  target_compile_options(edem_lane_types PRIVATE -mavx2 -mno-fma -ffp-contract=off)
endif()
