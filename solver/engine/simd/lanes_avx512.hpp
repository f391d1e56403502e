// The AVX-512 lane type: eight doubles, one pair (or element) a lane, for the 3-D loops
// (the 3-D contact law over touching entries, the 3-D element pass). The arithmetic is
// F4's (lanes_avx2.hpp) on registers twice as wide, every operation IEEE's, so each lane
// rounds as the scalar code does; the data movement builds on F4's: eight rows are two
// groups of four, transposed as F4 transposes them and joined.
//
// Only the AVX-512 unit includes this; like the AVX2 unit, everything here has internal
// linkage (test simd.avx2_symbols holds the unit to its entry points).
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "core/lanes.hpp"
#include "engine/simd/lanes_avx2.hpp"

namespace edem::simd {
namespace {

struct Move8;

// A lane mask: one bit a lane.
struct M8 {
  __mmask8 m;
};
struct F8 {
  __m512d v;
  F8() = default;
  F8(double x) : v(_mm512_set1_pd(x)) {}  // every lane x (the laws' constants)
  explicit F8(__m512d x) : v(x) {}
  static constexpr int width = 8;
  using Move = Move8;
};

[[gnu::always_inline]] inline F8 operator+(F8 a, F8 b) { return F8(_mm512_add_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F8 operator-(F8 a, F8 b) { return F8(_mm512_sub_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F8 operator*(F8 a, F8 b) { return F8(_mm512_mul_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F8 operator/(F8 a, F8 b) { return F8(_mm512_div_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F8 operator-(F8 a) {
  return F8(_mm512_xor_pd(a.v, _mm512_set1_pd(-0.0)));
}
[[gnu::always_inline]] inline F8& operator+=(F8& a, F8 b) { return a = a + b; }
// The comparisons as C++'s: false where either side is NaN, but != (true there).
[[gnu::always_inline]] inline M8 operator>(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)};
}
[[gnu::always_inline]] inline M8 operator>=(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)};
}
[[gnu::always_inline]] inline M8 operator<(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)};
}
[[gnu::always_inline]] inline M8 operator<=(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)};
}
[[gnu::always_inline]] inline M8 operator==(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)};
}
[[gnu::always_inline]] inline M8 operator!=(F8 a, F8 b) {
  return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)};
}
[[gnu::always_inline]] inline M8 operator&&(M8 a, M8 b) {
  return {static_cast<__mmask8>(a.m & b.m)};
}
[[gnu::always_inline]] inline M8 operator||(M8 a, M8 b) {
  return {static_cast<__mmask8>(a.m | b.m)};
}
[[gnu::always_inline]] inline M8 operator!(M8 a) { return {static_cast<__mmask8>(~a.m)}; }

[[gnu::always_inline]] inline F8 sqrt(F8 a) { return F8(_mm512_sqrt_pd(a.v)); }
[[gnu::always_inline]] inline F8 abs(F8 a) {
  return F8(_mm512_andnot_pd(_mm512_set1_pd(-0.0), a.v));
}
// As F4's: max_pd and min_pd return their second operand where either is NaN or both are
// zeros, so max_pd(b, a) is std::max(a, b) and min_pd(b, a) std::min(a, b).
[[gnu::always_inline]] inline F8 max(F8 a, F8 b) { return F8(_mm512_max_pd(b.v, a.v)); }
[[gnu::always_inline]] inline F8 min(F8 a, F8 b) { return F8(_mm512_min_pd(b.v, a.v)); }
[[gnu::always_inline]] inline F8 copysign(F8 magnitude, F8 sign) {
  const __m512d s = _mm512_set1_pd(-0.0);
  return F8(_mm512_or_pd(_mm512_andnot_pd(s, magnitude.v), _mm512_and_pd(s, sign.v)));
}
[[gnu::always_inline]] inline F8 select(M8 m, F8 a, F8 b) {
  return F8(_mm512_mask_blend_pd(m.m, b.v, a.v));
}
// Every lane computes what a mask guards; a select keeps the lanes it picks.
[[gnu::always_inline]] inline bool maybe(M8) { return true; }
[[gnu::always_inline]] inline int bits(M8 m) { return m.m; }
[[gnu::always_inline]] inline bool any(M8 m) { return m.m != 0; }
[[gnu::always_inline]] inline bool all(M8 m) { return m.m == 0xFF; }

// Halves of eight lanes, and eight lanes from two halves.
[[gnu::always_inline]] inline __m256d low(__m512d a) { return _mm512_castpd512_pd256(a); }
[[gnu::always_inline]] inline __m256d high(__m512d a) { return _mm512_extractf64x4_pd(a, 1); }
[[gnu::always_inline]] inline __m512d join(__m256d lo, __m256d hi) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(lo), hi, 1);
}

// Eight records of four doubles and four lanes of eight, either way: in[m] holds records m
// and m + 4 (one a half), out[k] field k of the eight records in record order; the same
// network maps fields back to record pairs. Two unpacks and two two-source permutes a
// pair of outputs, on the full width (two 4 x 4 transposes and their joins took twice
// the shuffles).
[[gnu::always_inline]] inline void transpose8x4(const __m512d (&in)[4], __m512d (&out)[4]) {
  const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d t0 = _mm512_unpacklo_pd(in[0], in[1]), t1 = _mm512_unpackhi_pd(in[0], in[1]);
  const __m512d t2 = _mm512_unpacklo_pd(in[2], in[3]), t3 = _mm512_unpackhi_pd(in[2], in[3]);
  out[0] = _mm512_permutex2var_pd(t0, even, t2);
  out[1] = _mm512_permutex2var_pd(t1, even, t3);
  out[2] = _mm512_permutex2var_pd(t0, odd, t2);
  out[3] = _mm512_permutex2var_pd(t1, odd, t3);
}

// What the 3-D vector loops move between memory and lanes, for F8 (as Move4 for F4).
struct Move8 {
  using Row2 = __m128d;
  using Row4 = __m256d;
  [[gnu::always_inline]] static void store(double* out, F8 a) { _mm512_storeu_pd(out, a.v); }
  [[gnu::always_inline]] static F8 load(const double* p) { return F8(_mm512_loadu_pd(p)); }
  [[gnu::always_inline]] static F8 gather(const double* a, const int* idx) {
    return F8(_mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx)), a, 8));
  }
  [[gnu::always_inline]] static F8 gather_field(const double* const* p, std::size_t k) {
    return F8(
        _mm512_set_pd(p[7][k], p[6][k], p[5][k], p[4][k], p[3][k], p[2][k], p[1][k], p[0][k]));
  }
  // Element rows of an array of 3-vectors as lanes (3-D only: the 2-D loops run on F4),
  // and the rows' differences b[js[m]] - b[is[m]] (taken before the transpose: the same
  // bits).
  template <int D>
  [[gnu::always_inline]] static law::LaneVec<F8, D> rows_of(const double* a, const int* idx) {
    static_assert(D == 3, "F8 serves the 3-D loops");
    __m512d z[4], c[4];
    for (int m = 0; m < 4; ++m) z[m] = join(row3(a + 3 * idx[m]), row3(a + 3 * idx[m + 4]));
    transpose8x4(z, c);
    return {F8(c[0]), F8(c[1]), F8(c[2])};
  }
  template <int D>
  [[gnu::always_inline]] static law::LaneVec<F8, D> row_differences(const double* a, const int* is,
                                                                    const int* js) {
    static_assert(D == 3, "F8 serves the 3-D loops");
    __m512d z[4], c[4];
    for (int m = 0; m < 4; ++m)
      z[m] = join(_mm256_sub_pd(row3(a + 3 * js[m]), row3(a + 3 * is[m])),
                  _mm256_sub_pd(row3(a + 3 * js[m + 4]), row3(a + 3 * is[m + 4])));
    transpose8x4(z, c);
    return {F8(c[0]), F8(c[1]), F8(c[2])};
  }
  // Eight records of 4 doubles as 4 lanes (record m's double k in lane m of out[k]).
  [[gnu::always_inline]] static void load_records4(double* const* p, F8 (&out)[4]) {
    __m512d z[4], c[4];
    for (int m = 0; m < 4; ++m) z[m] = join(_mm256_loadu_pd(p[m]), _mm256_loadu_pd(p[m + 4]));
    transpose8x4(z, c);
    for (int k = 0; k < 4; ++k) out[k] = F8(c[k]);
  }
  // Four lanes (a, b, c, d) as each lane's record of 4 doubles.
  [[gnu::always_inline]] static void records4(F8 a, F8 b, F8 c, F8 d, Row4 (&rows)[8]) {
    const __m512d in[4] = {a.v, b.v, c.v, d.v};
    __m512d z[4];
    transpose8x4(in, z);
    for (int m = 0; m < 4; ++m) rows[m] = low(z[m]), rows[m + 4] = high(z[m]);
  }
  // Two lanes (a, b) as each lane's record of 2 doubles.
  [[gnu::always_inline]] static void records2(F8 a, F8 b, Row2 (&rows)[8]) {
    const __m512d even = _mm512_unpacklo_pd(a.v, b.v);  // a0 b0 a2 b2 a4 b4 a6 b6
    const __m512d odd = _mm512_unpackhi_pd(a.v, b.v);   // a1 b1 a3 b3 ...
    rows[0] = _mm512_castpd512_pd128(even), rows[1] = _mm512_castpd512_pd128(odd);
    rows[2] = _mm512_extractf64x2_pd(even, 1), rows[3] = _mm512_extractf64x2_pd(odd, 1);
    rows[4] = _mm512_extractf64x2_pd(even, 2), rows[5] = _mm512_extractf64x2_pd(odd, 2);
    rows[6] = _mm512_extractf64x2_pd(even, 3), rows[7] = _mm512_extractf64x2_pd(odd, 3);
  }
  // Eight consecutive 3-vectors (24 doubles at p) as a vector of lanes, and back: two
  // groups of four, as Move4 moves them.
  [[gnu::always_inline]] static law::LaneVec<F8, 3> vectors3(const double* p) {
    const auto lo = Move4::vectors3(p), hi = Move4::vectors3(p + 12);
    return {F8(join(lo.x().v, hi.x().v)), F8(join(lo.y().v, hi.y().v)),
            F8(join(lo.z().v, hi.z().v))};
  }
  [[gnu::always_inline]] static void put_vectors3(double* p, const law::LaneVec<F8, 3>& v) {
    Move4::put_vectors3(p, {F4(low(v.x().v)), F4(low(v.y().v)), F4(low(v.z().v))});
    Move4::put_vectors3(p + 12, {F4(high(v.x().v)), F4(high(v.y().v)), F4(high(v.z().v))});
  }
  // Lane m's value of a to its maximum with `into` (std::max's order, lane by lane).
  [[gnu::always_inline]] static double max_of(F8 a, double into) {
    alignas(64) double v[8];
    _mm512_store_pd(v, a.v);
    for (int m = 0; m < 8; ++m) into = v[m] > into ? v[m] : into;
    return into;
  }
  [[gnu::always_inline]] static void add(double* p, Row4 r) { Move4::add(p, r); }
  [[gnu::always_inline]] static void sub(double* p, Row4 r) { Move4::sub(p, r); }
  [[gnu::always_inline]] static void add(double* p, Row2 r) { Move4::add(p, r); }
  [[gnu::always_inline]] static void sub(double* p, Row2 r) { Move4::sub(p, r); }
  [[gnu::always_inline]] static void put(double* p, Row4 r) { Move4::put(p, r); }
  // Of eight consecutive records of 4 doubles at p: bit m set where record m's doubles 1
  // to 3 are not all zero bits (two records a register, the first double of each masked
  // out).
  [[gnu::always_inline]] static int nonzero_tails(const double* p) {
    int out = 0;
    for (int h = 0; h < 4; ++h) {
      const __m512i r = _mm512_castpd_si512(_mm512_loadu_pd(p + 8 * h));
      const unsigned m = _mm512_mask_test_epi64_mask(0xEE, r, r);
      out |= ((m & 0x0F) != 0) << (2 * h) | ((m & 0xF0) != 0) << (2 * h + 1);
    }
    return out;
  }
  // first + m for each lane m whose bit is set, in lane order, appended to out at n;
  // returns the new length. Writes all eight slots from out + n (the caller leaves room):
  // a compress in a register and one store (on AMD's Zen 4 a compress straight to memory
  // is microcoded and slow).
  [[gnu::always_inline]] static std::size_t append_lanes(std::uint32_t* out, std::size_t n,
                                                         int lanes, std::size_t first) {
    const __m256i m = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(first)),
                                       _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + n),
                        _mm256_maskz_compress_epi32(static_cast<__mmask8>(lanes), m));
    return n + static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(lanes)));
  }
};

}  // namespace
}  // namespace edem::simd

namespace edem::law {
template <>
struct Number<simd::F8> {
  using Mask = simd::M8;
  static constexpr int width = 8;
};
}  // namespace edem::law
