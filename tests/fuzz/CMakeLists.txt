# The libFuzzer target (clang only: cmake --preset fuzz). The parser library is built
# with coverage instrumentation and the sanitizers by the preset's flags.
add_executable(edem_fuzz_scene fuzz_scene.cpp)
target_link_libraries(edem_fuzz_scene PRIVATE edem_scene)
target_compile_options(edem_fuzz_scene PRIVATE -fsanitize=fuzzer)
target_link_options(edem_fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
