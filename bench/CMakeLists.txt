add_executable(edem_bench bench_settling.cpp)
target_link_libraries(edem_bench PRIVATE edem_core benchmark::benchmark)
