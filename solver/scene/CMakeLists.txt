# Scene files: the YAML reader (values, overrides, the builder section by section), one
# reader per generator (generators/, with the table from key to reader), the geometry
# builders, the checks and the resolved writer. No OpenMP: the fuzz build uses it alone.
edem_library(edem_scene
  reader.cpp values.cpp scene_builder.cpp laboratory.cpp resolved.cpp keys.cpp builders_2d.cpp builders_3d.cpp
  generators/lattice.cpp generators/element_line.cpp generators/element_polyline.cpp
  generators/element_plane.cpp generators/polyhedron.cpp generators/hollow_square.cpp
  generators/polygon.cpp generators/assembly.cpp generators/irregular_blocks.cpp
  generators/random_packing.cpp)
target_link_libraries(edem_scene PUBLIC edem_model yaml-cpp)
# Built as one unity unit: each file parses yaml-cpp, Eigen and the scene headers, which
# were most of the library's compile time (183 s of CPU in a release build as 17 units,
# 30 s as one; 308 s under the sanitizers). A file's helpers live in its own unnamed
# namespace, and two files may not give them the same name.
set_target_properties(edem_scene PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
