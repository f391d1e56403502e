# Geometry, element state, memory, errors, the cell grid, atomic files and number format.
edem_library(edem_core grid.cpp output.cpp)
target_link_libraries(edem_core PUBLIC Eigen3::Eigen)
