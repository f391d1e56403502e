# Scene files: the YAML reader, the 2-D and 3-D generators, the checks and the resolved
# writer. No OpenMP: the fuzz build uses it alone.
edem_library(edem_scene reader.cpp keys.cpp generators_2d.cpp generators_3d.cpp)
target_link_libraries(edem_scene PUBLIC edem_model yaml-cpp)
