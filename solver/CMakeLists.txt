# The scene library: YAML scene files to a validated Scene (config, generators, the
# neighbour grid the overlap check uses, the pore-springs and critical step the time-step
# check needs, number formatting). No OpenMP: the fuzz build
# uses it alone.
add_library(edem_scene
  src/config.cpp
  src/builders.cpp
  src/builders_3d.cpp
  src/neighbor_grid.cpp
  src/pore_spring.cpp
  src/critical_step.cpp
  src/output.cpp)
target_include_directories(edem_scene PUBLIC include)
target_link_libraries(edem_scene PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_options(edem_scene PRIVATE -Wall -Wextra -Wpedantic)
if(EDEM_FUZZ)
  return()
endif()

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
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "Recording the git commit and compiler flags"
  VERBATIM)

# The engine: elements, contact law, pore-springs and fracture, neighbour search, the
# integrator per dimension, stability guards, the energy ledger and checkpoints of the
# state. It reads a Scene (plain data) and knows no file format.
add_library(edem_engine
  src/bodies.cpp
  src/simulation.cpp
  src/pair_loops.cpp
  src/simd_kernels_avx2.cpp)
# The vector loops: AVX2 without FMA (no product and sum fused, so each lane rounds as the
# scalar code does), chosen at run time; elsewhere the unit only says it has none.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 EDEM_HAS_AVX2_FLAG)
if(EDEM_HAS_AVX2_FLAG AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(src/simd_kernels_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
endif()
target_link_libraries(edem_engine PUBLIC edem_scene PRIVATE OpenMP::OpenMP_CXX)
# sqrt without the errno branch: nothing here reads errno.
target_compile_options(edem_engine PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)

# The outputs of a run: the run loop with its files (series, frames, breaks, metrics,
# summary, resolved scene, checkpoints of a run), fracture metrics, VTK and progress.
add_library(edem_output
  ${build_info_cpp}
  src/metrics.cpp
  src/progress.cpp
  src/vtk_output.cpp
  src/run.cpp)
add_dependencies(edem_output edem_build_info)
target_link_libraries(edem_output PUBLIC edem_engine)
target_compile_options(edem_output PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)

# Everything a program that runs scenes links: input, engine and output.
add_library(edem_core INTERFACE)
target_link_libraries(edem_core INTERFACE edem_scene edem_engine edem_output)

add_executable(edem app/main.cpp)
target_link_libraries(edem PRIVATE edem_core CLI11::CLI11)
target_compile_options(edem PRIVATE -Wall -Wextra -Wpedantic)
