// The AVX-512 unit: the 3-D vector loops (the contact law over touching entries, the
// bond law, the element pass) instantiated for the lane type F8 (eight doubles: lanes_avx512.hpp),
// behind the entry points of kernels.hpp; chosen at run time where the processor has
// AVX-512 F, DQ and VL. Eigen refuses AVX-512 without FMA, so this unit is not compiled with
// -mno-fma as the AVX2 one is: -ffp-contract=off keeps the compiler from fusing a
// product and a sum, and the lane type's operations are separate multiply and add
// intrinsics, so each lane still rounds as the scalar code does (the tests hold the two
// to the bit).
#include "engine/simd/kernels.hpp"

#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(EDEM_FP_CONTRACT_OFF)
#include "engine/simd/bond_loops.hpp"
#include "engine/simd/contact_loops.hpp"
#include "engine/simd/element_loops.hpp"
#include "engine/simd/lanes_avx512.hpp"

namespace edem::simd {

bool avx512_available() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

#define EDEM_LOOPS(M)                                                          \
  void contacts_3d_avx512(ContactLoop3<M>& loop) { contacts_3d_on<F8>(loop); } \
  void screen_3d_avx512(Screen3<M>& screen) { screen_3d_on<F8>(screen); }
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_LOOPS)
#undef EDEM_LOOPS

std::size_t open_elements_3d_avx512(std::size_t k, std::size_t end, ElementPass3& pass) {
  return open_elements_3d_on<F8>(k, end, pass);
}

BondStop pore_springs_3d_avx512(std::size_t lo, std::size_t hi, const BondLoop<3>& loop) {
  return pore_springs_on<F8>(lo, hi, loop);
}

}  // namespace edem::simd

#else  // no AVX-512 here: the 4-lane and scalar loops only

#include <cstdlib>

namespace edem::simd {
bool avx512_available() { return false; }
#define EDEM_LOOPS(M)                                         \
  void contacts_3d_avx512(ContactLoop3<M>&) { std::abort(); } \
  void screen_3d_avx512(Screen3<M>&) { std::abort(); }
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_LOOPS)
#undef EDEM_LOOPS
std::size_t open_elements_3d_avx512(std::size_t, std::size_t, ElementPass3&) { std::abort(); }
BondStop pore_springs_3d_avx512(std::size_t, std::size_t, const BondLoop<3>&) { std::abort(); }
}  // namespace edem::simd

#endif
