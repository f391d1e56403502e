# The engine: the step loop of Fig. 6, the pair loops (contacts, planar walls,
# pore-springs) with their vector forms, the Verlet list, the integrator, the stability
# guards and the energy ledger. It reads a Scene (plain data) and knows no file format.
edem_library(edem_engine simulation.cpp pair_loops.cpp neighbor_list.cpp simd_kernels_avx2.cpp)
# The vector loops: AVX2 without FMA (no product and sum fused, so each lane rounds as the
# scalar code does), chosen at run time; elsewhere the unit only says it has none.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 EDEM_HAS_AVX2_FLAG)
if(EDEM_HAS_AVX2_FLAG AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(simd_kernels_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
endif()
target_link_libraries(edem_engine PUBLIC edem_model PRIVATE OpenMP::OpenMP_CXX)
# sqrt without the errno branch: nothing here reads errno.
target_compile_options(edem_engine PRIVATE -fno-math-errno)
