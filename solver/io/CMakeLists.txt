# The outputs of a run: the run loop with its files (series, frames, breaks, metrics,
# summary, resolved scene, checkpoints of a run), VTK, progress and provenance.
# Provenance: regenerated on every build (the target always runs; the file changes only
# when the commit, the dirty flag, the compiler or the flags do).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(EDEM_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
string(STRIP "${EDEM_CXX_FLAGS}" EDEM_CXX_FLAGS)
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(edem_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info_cpp}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${EDEM_CXX_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "Recording the git commit and compiler flags"
  VERBATIM)
edem_library(edem_io ${build_info_cpp} progress.cpp vtk_output.cpp hdf5_tables.cpp output_tables.cpp
  run.cpp)
add_dependencies(edem_io edem_build_info)
find_package(ZLIB REQUIRED)
# FindHDF5 probes with the C compiler (g++ brings gcc).
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
target_link_libraries(edem_io PUBLIC edem_analysis PRIVATE ZLIB::ZLIB HDF5::HDF5 OpenMP::OpenMP_CXX)
target_compile_options(edem_io PRIVATE -fno-math-errno)
