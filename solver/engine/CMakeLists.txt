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

# The 8-lane unit for the 3-D loops (AVX-512 F and DQ), the same way. Eigen refuses
# AVX-512 without FMA, so the unit has FMA instructions available: -ffp-contract=off
# keeps the compiler from fusing a product and a sum, the lane type writes none, and the
# unit compiles its loops only when that flag is given (EDEM_FP_CONTRACT_OFF).
add_library(edem_simd_avx512 OBJECT simd/kernels_avx512.cpp)
target_include_directories(edem_simd_avx512 PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(edem_simd_avx512 PUBLIC Eigen3::Eigen)
target_compile_options(edem_simd_avx512 PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
check_cxx_compiler_flag(-mavx512f EDEM_HAS_AVX512_FLAG)
if(EDEM_HAS_AVX512_FLAG AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_compile_options(edem_simd_avx512 PRIVATE -mavx512f -mavx512dq -mavx512vl -mfma
                                                  -ffp-contract=off)
  target_compile_definitions(edem_simd_avx512 PRIVATE EDEM_FP_CONTRACT_OFF)
  # GCC 12's AVX-512 headers start many intrinsics from _mm512_undefined_pd(), a variable
  # initialised from itself, which -W(maybe-)uninitialized reports where they inline
  # (GCC bug 105593): silenced for this unit alone.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(edem_simd_avx512 PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endif()

# contacts.cpp first: the baseline unit of the contact loops, the longest to compile.
edem_library(edem_engine contacts.cpp simulation.cpp bonds.cpp neighbor_list.cpp stability_guard.cpp walls.cpp
             $<TARGET_OBJECTS:edem_simd_avx2> $<TARGET_OBJECTS:edem_simd_avx512>)
target_link_libraries(edem_engine PUBLIC edem_model PRIVATE OpenMP::OpenMP_CXX)
# sqrt without the errno branch: nothing here reads errno.
target_compile_options(edem_engine PRIVATE -fno-math-errno)
