add_library(edem_core
  src/config.cpp
  src/builders.cpp
  src/neighbor_grid.cpp
  src/pore_spring.cpp
  src/bodies.cpp
  src/simulation.cpp
  src/output.cpp
  src/metrics.cpp
  src/run.cpp)
target_include_directories(edem_core PUBLIC include)
target_link_libraries(edem_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(edem_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(edem_core PUBLIC EDEM_VERSION="${PROJECT_VERSION}")

add_executable(edem app/main.cpp)
target_link_libraries(edem PRIVATE edem_core CLI11::CLI11)
target_compile_options(edem PRIVATE -Wall -Wextra -Wpedantic)
