# The command line: edem check | run.
add_executable(edem main.cpp)
target_link_libraries(edem PRIVATE edem_lib CLI11::CLI11)
target_compile_options(edem PRIVATE -Wall -Wextra -Wpedantic)
# Where the README, the workflow and the tests look for it.
set_target_properties(edem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/solver)
