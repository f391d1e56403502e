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
