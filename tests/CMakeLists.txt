add_executable(edem_tests
  test_contact.cpp
  test_pore_spring.cpp
  test_rigid_body.cpp
  test_energy.cpp
  test_config_errors.cpp
  test_cli.cpp
  test_neighbors.cpp
  test_loads.cpp
  test_scenes.cpp)
target_link_libraries(edem_tests PRIVATE edem_core GTest::gtest_main)
target_compile_definitions(edem_tests PRIVATE EDEM_BINARY="$<TARGET_FILE:edem>"
                                              EDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              EDEM_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(edem_tests edem)
include(GoogleTest)
gtest_discover_tests(edem_tests)
