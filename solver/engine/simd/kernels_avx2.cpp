// The AVX2 unit: the vector loops (engine/simd/*_loops.hpp) instantiated for the lane type
// F4 (four doubles: lanes_avx2.hpp), behind the entry points of kernels.hpp. Compiled
// with -mavx2 and without FMA (no product and sum fused), so each lane rounds as the
// scalar code does; chosen at run time where the processor has AVX2.
#include "engine/simd/kernels.hpp"

#if defined(__AVX2__) && !defined(__FMA__)
#include "engine/simd/bond_loops.hpp"
#include "engine/simd/contact_loops.hpp"
#include "engine/simd/element_loops.hpp"
#include "engine/simd/lanes_avx2.hpp"

namespace edem::simd {

bool avx2_available() { return __builtin_cpu_supports("avx2"); }

#define EDEM_LOOPS(M)                                                        \
  void contacts_avx2(std::size_t lo, std::size_t hi, ContactLoop<M>& loop) { \
    contacts_2d_on<F4>(lo, hi, loop);                                        \
  }                                                                          \
  void contacts_3d_avx2(ContactLoop3<M>& loop) { contacts_3d_on<F4>(loop); } \
  void screen_3d_avx2(Screen3<M>& screen) { screen_3d_on<F4>(screen); }
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_LOOPS)
#undef EDEM_LOOPS

std::size_t open_elements_3d_avx2(std::size_t k, std::size_t end, ElementPass3& pass) {
  return open_elements_3d_on<F4>(k, end, pass);
}

BondStop pore_springs_avx2(std::size_t lo, std::size_t hi, const BondLoop<2>& loop) {
  return pore_springs_on<F4>(lo, hi, loop);
}

BondStop pore_springs_3d_avx2(std::size_t lo, std::size_t hi, const BondLoop<3>& loop) {
  return pore_springs_on<F4>(lo, hi, loop);
}

}  // namespace edem::simd

#else  // no AVX2 here: the scalar loops only

#include <cstdlib>

namespace edem::simd {
bool avx2_available() { return false; }
BondStop pore_springs_avx2(std::size_t, std::size_t, const BondLoop<2>&) { std::abort(); }
BondStop pore_springs_3d_avx2(std::size_t, std::size_t, const BondLoop<3>&) { std::abort(); }
#define EDEM_LOOPS(M)                                                             \
  void contacts_avx2(std::size_t, std::size_t, ContactLoop<M>&) { std::abort(); } \
  void contacts_3d_avx2(ContactLoop3<M>&) { std::abort(); }                       \
  void screen_3d_avx2(Screen3<M>&) { std::abort(); }
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_LOOPS)
#undef EDEM_LOOPS
std::size_t open_elements_3d_avx2(std::size_t, std::size_t, ElementPass3&) { std::abort(); }
}  // namespace edem::simd

#endif
