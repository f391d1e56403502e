// The AVX2 lane type: four doubles, one pair (or element) a lane, in which the vector
// loops run the laws (core/lanes.hpp's vocabulary), and the data movement those loops
// need (gathers of the elements' rows, the transposes of rows and lanes).
//
// Only the AVX2 unit includes this, and everything here has internal linkage (an
// unnamed namespace): no function compiled for AVX2 can stand in, at link time, for
// the baseline code of another unit on a processor without it (the laws it instantiates
// take the lane type, which no other unit names). The test `simd.avx2_symbols` holds
// the unit to that.
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "core/lanes.hpp"

namespace edem::simd {
namespace {

struct Move4;  // what the loops move to and from lanes (below)

// A lane mask: all bits set where true.
struct M4 {
  __m256d m;
};
struct F4 {
  __m256d v;
  F4() = default;
  F4(double x) : v(_mm256_set1_pd(x)) {}  // every lane x (the laws' constants)
  explicit F4(__m256d x) : v(x) {}
  static constexpr int width = 4;
  using Move = Move4;
};

[[gnu::always_inline]] inline F4 operator+(F4 a, F4 b) { return F4(_mm256_add_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F4 operator-(F4 a, F4 b) { return F4(_mm256_sub_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F4 operator*(F4 a, F4 b) { return F4(_mm256_mul_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F4 operator/(F4 a, F4 b) { return F4(_mm256_div_pd(a.v, b.v)); }
[[gnu::always_inline]] inline F4 operator-(F4 a) {
  return F4(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)));
}
[[gnu::always_inline]] inline F4& operator+=(F4& a, F4 b) { return a = a + b; }
// The comparisons as C++'s: false where either side is NaN, but != (true there).
[[gnu::always_inline]] inline M4 operator>(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)};
}
[[gnu::always_inline]] inline M4 operator>=(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)};
}
[[gnu::always_inline]] inline M4 operator<(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)};
}
[[gnu::always_inline]] inline M4 operator<=(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)};
}
[[gnu::always_inline]] inline M4 operator==(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)};
}
[[gnu::always_inline]] inline M4 operator!=(F4 a, F4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)};
}
[[gnu::always_inline]] inline M4 operator&&(M4 a, M4 b) { return {_mm256_and_pd(a.m, b.m)}; }
[[gnu::always_inline]] inline M4 operator||(M4 a, M4 b) { return {_mm256_or_pd(a.m, b.m)}; }
[[gnu::always_inline]] inline M4 operator!(M4 a) {
  return {_mm256_xor_pd(a.m, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)))};
}

[[gnu::always_inline]] inline F4 sqrt(F4 a) { return F4(_mm256_sqrt_pd(a.v)); }
[[gnu::always_inline]] inline F4 abs(F4 a) {
  return F4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v));
}
// std::max(a, b) is (a < b) ? b : a, which max_pd(b, a) is, NaNs and signed zeros
// included; std::min(a, b) is (b < a) ? b : a, min_pd(b, a).
[[gnu::always_inline]] inline F4 max(F4 a, F4 b) { return F4(_mm256_max_pd(b.v, a.v)); }
[[gnu::always_inline]] inline F4 min(F4 a, F4 b) { return F4(_mm256_min_pd(b.v, a.v)); }
[[gnu::always_inline]] inline F4 copysign(F4 magnitude, F4 sign) {
  const __m256d s = _mm256_set1_pd(-0.0);
  return F4(_mm256_or_pd(_mm256_andnot_pd(s, magnitude.v), _mm256_and_pd(s, sign.v)));
}
[[gnu::always_inline]] inline F4 select(M4 m, F4 a, F4 b) {
  return F4(_mm256_blendv_pd(b.v, a.v, m.m));
}
// Every lane computes what a mask guards; a select keeps the lanes it picks.
[[gnu::always_inline]] inline bool maybe(M4) { return true; }
[[gnu::always_inline]] inline int bits(M4 m) { return _mm256_movemask_pd(m.m); }
[[gnu::always_inline]] inline bool any(M4 m) { return bits(m) != 0; }
[[gnu::always_inline]] inline bool all(M4 m) { return bits(m) == 0xF; }
// Four lanes to memory and back.
[[gnu::always_inline]] inline void store(double* out, F4 a) { _mm256_storeu_pd(out, a.v); }
[[gnu::always_inline]] inline F4 load(const double* p) { return F4(_mm256_loadu_pd(p)); }

// The 4 x 4 transpose: rows r0 .. r3 to columns c0 .. c3 (and back).
[[gnu::always_inline]] inline void transpose4(__m256d r0, __m256d r1, __m256d r2, __m256d r3,
                                              __m256d& c0, __m256d& c1, __m256d& c2, __m256d& c3) {
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Lanes (x, y) of four 2-vectors p0 .. p3 as an x row and a y row.
[[gnu::always_inline]] inline void split_xy(__m128d p0, __m128d p1, __m128d p2, __m128d p3,
                                            __m256d& xs, __m256d& ys) {
  const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(p0), p2, 1);  // p0, p2
  const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(p1), p3, 1);  // p1, p3
  xs = _mm256_unpacklo_pd(a, b);
  ys = _mm256_unpackhi_pd(a, b);
}
// Lane m's (a_m, b_m) for m = 0 .. 3: a row pair back to one 2-vector a lane.
[[gnu::always_inline]] inline void lane_pairs(__m256d a, __m256d b, __m128d out[4]) {
  const __m256d lo = _mm256_unpacklo_pd(a, b);  // lanes 0, 2
  const __m256d hi = _mm256_unpackhi_pd(a, b);  // lanes 1, 3
  out[0] = _mm256_castpd256_pd128(lo), out[1] = _mm256_castpd256_pd128(hi);
  out[2] = _mm256_extractf128_pd(lo, 1), out[3] = _mm256_extractf128_pd(hi, 1);
}

// Three doubles of a row (the fourth lane zero, never read: the last element's row may
// end the array).
[[gnu::always_inline]] inline __m256d row3(const double* p) {
  return _mm256_maskload_pd(p, _mm256_setr_epi64x(-1, -1, -1, 0));
}

// What the vector loops (engine/simd/*_loops.hpp) move between memory and lanes, for the
// lane type F4: the loops name it through their lane type (L::gather, ...), so that a
// wider lane type brings its own.
struct Move4 {
  // A record of 2 or 4 doubles of one lane (a contribution to a sum, an entry).
  using Row2 = __m128d;
  using Row4 = __m256d;
  [[gnu::always_inline]] static void store(double* out, F4 a) { _mm256_storeu_pd(out, a.v); }
  [[gnu::always_inline]] static F4 load(const double* p) { return F4(_mm256_loadu_pd(p)); }
  // a[idx[m]] a lane; p[m][k] a lane (field k of four records).
  [[gnu::always_inline]] static F4 gather(const double* a, const int* idx) {
    return F4(_mm256_set_pd(a[idx[3]], a[idx[2]], a[idx[1]], a[idx[0]]));
  }
  [[gnu::always_inline]] static F4 gather_field(const double* const* p, std::size_t k) {
    return F4(_mm256_set_pd(p[3][k], p[2][k], p[1][k], p[0][k]));
  }
  // Element rows of an array of D-vectors (D doubles an element) as a vector of lanes:
  // a[idx[m]], and b[js[m]] - b[is[m]] (the difference taken before the transpose: the
  // same bits, half the shuffles).
  template <int D>
  [[gnu::always_inline]] static law::LaneVec<F4, D> rows_of(const double* a, const int* idx) {
    if constexpr (D == 2) {
      __m256d x, y;
      split_xy(_mm_loadu_pd(a + 2 * idx[0]), _mm_loadu_pd(a + 2 * idx[1]),
               _mm_loadu_pd(a + 2 * idx[2]), _mm_loadu_pd(a + 2 * idx[3]), x, y);
      return {F4(x), F4(y)};
    } else {
      __m256d x, y, z, unused;
      transpose4(row3(a + 3 * idx[0]), row3(a + 3 * idx[1]), row3(a + 3 * idx[2]),
                 row3(a + 3 * idx[3]), x, y, z, unused);
      return {F4(x), F4(y), F4(z)};
    }
  }
  template <int D>
  [[gnu::always_inline]] static law::LaneVec<F4, D> row_differences(const double* a, const int* is,
                                                                    const int* js) {
    if constexpr (D == 2) {
      __m256d x, y;
      split_xy(_mm_sub_pd(_mm_loadu_pd(a + 2 * js[0]), _mm_loadu_pd(a + 2 * is[0])),
               _mm_sub_pd(_mm_loadu_pd(a + 2 * js[1]), _mm_loadu_pd(a + 2 * is[1])),
               _mm_sub_pd(_mm_loadu_pd(a + 2 * js[2]), _mm_loadu_pd(a + 2 * is[2])),
               _mm_sub_pd(_mm_loadu_pd(a + 2 * js[3]), _mm_loadu_pd(a + 2 * is[3])), x, y);
      return {F4(x), F4(y)};
    } else {
      __m256d x, y, z, unused;
      transpose4(_mm256_sub_pd(row3(a + 3 * js[0]), row3(a + 3 * is[0])),
                 _mm256_sub_pd(row3(a + 3 * js[1]), row3(a + 3 * is[1])),
                 _mm256_sub_pd(row3(a + 3 * js[2]), row3(a + 3 * is[2])),
                 _mm256_sub_pd(row3(a + 3 * js[3]), row3(a + 3 * is[3])), x, y, z, unused);
      return {F4(x), F4(y), F4(z)};
    }
  }
  // Four records of 4 doubles as 4 lanes (record m's double k in lane m of out[k]).
  [[gnu::always_inline]] static void load_records4(double* const* p, F4 (&out)[4]) {
    transpose4(_mm256_loadu_pd(p[0]), _mm256_loadu_pd(p[1]), _mm256_loadu_pd(p[2]),
               _mm256_loadu_pd(p[3]), out[0].v, out[1].v, out[2].v, out[3].v);
  }
  // Four lanes (a, b, c, d) as each lane's record of 4 doubles, and two as records of 2.
  [[gnu::always_inline]] static void records4(F4 a, F4 b, F4 c, F4 d, Row4 (&rows)[4]) {
    transpose4(a.v, b.v, c.v, d.v, rows[0], rows[1], rows[2], rows[3]);
  }
  [[gnu::always_inline]] static void records2(F4 a, F4 b, Row2 (&rows)[4]) {
    lane_pairs(a.v, b.v, rows);
  }
  // Four consecutive 3-vectors (12 doubles at p) as a vector of lanes, and back.
  [[gnu::always_inline]] static law::LaneVec<F4, 3> vectors3(const double* p) {
    const __m256d a0 = _mm256_loadu_pd(p);      // x0 y0 z0 x1
    const __m256d a1 = _mm256_loadu_pd(p + 4);  // y1 z1 x2 y2
    const __m256d a2 = _mm256_loadu_pd(p + 8);  // z2 x3 y3 z3
    return {
        F4(_mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b0100), a2, 0b0010),
                                 0x6C)),
        F4(_mm256_permute_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b1001), a2, 0b0100), 0b0101)),
        F4(_mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b0010), a2, 0b1001),
                                 0xC6))};
  }
  [[gnu::always_inline]] static void put_vectors3(double* p, const law::LaneVec<F4, 3>& v) {
    const __m256d xs = _mm256_permute4x64_pd(v.x().v, 0x6C);  // x0 x3 x2 x1
    const __m256d ys = _mm256_permute_pd(v.y().v, 0b0101);    // y1 y0 y3 y2
    const __m256d zs = _mm256_permute4x64_pd(v.z().v, 0xC6);  // z2 z1 z0 z3
    _mm256_storeu_pd(p, _mm256_blend_pd(_mm256_blend_pd(xs, ys, 0b0010), zs, 0b0100));
    _mm256_storeu_pd(p + 4, _mm256_blend_pd(_mm256_blend_pd(ys, zs, 0b0010), xs, 0b0100));
    _mm256_storeu_pd(p + 8, _mm256_blend_pd(_mm256_blend_pd(zs, xs, 0b0010), ys, 0b0100));
  }
  // Lane m's value of a to its maximum with `into` (std::max's order, lane by lane).
  [[gnu::always_inline]] static double max_of(F4 a, double into) {
    alignas(32) double v[4];
    _mm256_store_pd(v, a.v);
    for (int m = 0; m < 4; ++m) into = v[m] > into ? v[m] : into;
    return into;
  }
  // A record added to (or taken from) the doubles at p.
  [[gnu::always_inline]] static void add(double* p, Row4 r) {
    _mm256_storeu_pd(p, _mm256_add_pd(_mm256_loadu_pd(p), r));
  }
  [[gnu::always_inline]] static void sub(double* p, Row4 r) {
    _mm256_storeu_pd(p, _mm256_sub_pd(_mm256_loadu_pd(p), r));
  }
  [[gnu::always_inline]] static void add(double* p, Row2 r) {
    _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), r));
  }
  [[gnu::always_inline]] static void sub(double* p, Row2 r) {
    _mm_storeu_pd(p, _mm_sub_pd(_mm_loadu_pd(p), r));
  }
  [[gnu::always_inline]] static void put(double* p, Row4 r) { _mm256_storeu_pd(p, r); }
  // Of four consecutive records of 4 doubles at p: bit m set where record m's doubles 1
  // to 3 are not all zero bits.
  [[gnu::always_inline]] static int nonzero_tails(const double* p) {
    const __m256i tail = _mm256_setr_epi64x(0, -1, -1, -1);
    int out = 0;
    for (int m = 0; m < 4; ++m) {
      const __m256i r = _mm256_castpd_si256(_mm256_loadu_pd(p + 4 * m));
      out |= (_mm256_testz_si256(r, tail) == 0) << m;
    }
    return out;
  }
  // first + m for each lane m whose bit is set, in lane order, appended to out at n;
  // returns the new length. Writes up to four slots from out + n (the caller leaves room).
  [[gnu::always_inline]] static std::size_t append_lanes(std::uint32_t* out, std::size_t n,
                                                         int lanes, std::size_t first) {
    for (int m = 0; m < 4; ++m) {
      out[n] = static_cast<std::uint32_t>(first + m);
      n += lanes >> m & 1;
    }
    return n;
  }
};

}  // namespace
}  // namespace edem::simd

namespace edem::law {
template <>
struct Number<simd::F4> {
  using Mask = simd::M4;
  static constexpr int width = 4;
};
}  // namespace edem::law
