# The engine: the step loop of Fig. 6, the pair loops (contacts, planar walls,
# pore-springs) with their vector forms, the Verlet list, the integrator, the stability
# guards and the energy ledger. It reads a Scene (plain data) and knows no file format.
#
# The vector loops (simd/): the laws on AVX2 lanes, without FMA (no product and sum
# fused, so each lane rounds as the scalar code does), chosen at run time; elsewhere the
# unit only says it has none. A unit of its own, whose every inline function takes the
# lane type (test simd.avx2_symbols): nothing compiled for AVX2 stands in for baseline code.
add_library(edem_simd_avx2 OBJECT simd/kernels_avx2.cpp)
target_include_directories(edem_simd_avx2 PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(edem_simd_avx2 PUBLIC Eigen3::Eigen)
target_compile_options(edem_simd_avx2 PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 EDEM_HAS_AVX2_FLAG)
if(EDEM_HAS_AVX2_FLAG AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_compile_options(edem_simd_avx2 PRIVATE -mavx2 -mno-fma -ffp-contract=off)
endif()

edem_library(edem_engine simulation.cpp contacts.cpp bonds.cpp neighbor_list.cpp stability_guard.cpp walls.cpp
             $<TARGET_OBJECTS:edem_simd_avx2>)
target_link_libraries(edem_engine PUBLIC edem_model PRIVATE OpenMP::OpenMP_CXX)
# sqrt without the errno branch: nothing here reads errno.
target_compile_options(edem_engine PRIVATE -fno-math-errno)
