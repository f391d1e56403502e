// The lane of width 1: `double`, the baseline unit's lane type, so that the contact loops
// (contact_loops.hpp) are written once over the lane type and the scalar loops are their
// instance on one pair at a time (as Highway's scalar target). Its vectors are Eigen's
// (law::V<double, D>), so it keeps the scalar code's bits; its masks are bool, and
// maybe() branches, so masked work is skipped where a lane of one does not need it.
// A vector lane type brings its own width and data movement (L::width, L::Move).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/lanes.hpp"

namespace edem::simd {
namespace {

template <class L>
struct LaneOf {
  static constexpr int width = L::width;
  using Move = typename L::Move;
};
template <class L>
inline constexpr int kWidth = LaneOf<L>::width;
template <class L>
using MoveOf = typename LaneOf<L>::Move;

// What the loops move between memory and a lane of one double (Move4's vocabulary,
// lanes_avx2.hpp, for one pair).
struct Move1 {
  // A record of 2 or 4 doubles of the lane (a contribution to a sum, an entry).
  struct Row2 {
    double v[2];
  };
  struct Row4 {
    double v[4];
  };
  [[gnu::always_inline]] static void store(double* out, double a) { *out = a; }
  [[gnu::always_inline]] static double gather(const double* a, const int* idx) { return a[idx[0]]; }
  [[gnu::always_inline]] static double gather_field(const double* const* p, std::size_t k) {
    return p[0][k];
  }
  template <int D>
  [[gnu::always_inline]] static Eigen::Matrix<double, D, 1> rows_of(const double* a,
                                                                    const int* idx) {
    return Eigen::Map<const Eigen::Matrix<double, D, 1>>(a + D * idx[0]);
  }
  template <int D>
  [[gnu::always_inline]] static Eigen::Matrix<double, D, 1> row_differences(const double* a,
                                                                            const int* is,
                                                                            const int* js) {
    using V = Eigen::Matrix<double, D, 1>;
    return V(Eigen::Map<const V>(a + D * js[0]) - Eigen::Map<const V>(a + D * is[0]));
  }
  [[gnu::always_inline]] static void load_records4(double* const* p, double (&out)[4]) {
    std::memcpy(out, p[0], sizeof(out));
  }
  [[gnu::always_inline]] static void records4(double a, double b, double c, double d,
                                              Row4 (&rows)[1]) {
    rows[0] = {{a, b, c, d}};
  }
  [[gnu::always_inline]] static void records2(double a, double b, Row2 (&rows)[1]) {
    rows[0] = {{a, b}};
  }
  // A record added to (or taken from) the doubles at p. (One double at a time: SSE2 pairs
  // took 3.6 % more instructions in the 2-D loop, for the shuffles that build them.)
  template <class R>
  [[gnu::always_inline]] static void add(double* p, const R& r) {
    for (std::size_t k = 0; k < sizeof(r.v) / sizeof(double); ++k) p[k] += r.v[k];
  }
  template <class R>
  [[gnu::always_inline]] static void sub(double* p, const R& r) {
    for (std::size_t k = 0; k < sizeof(r.v) / sizeof(double); ++k) p[k] -= r.v[k];
  }
  [[gnu::always_inline]] static void put(double* p, const Row4& r) {
    std::memcpy(p, r.v, sizeof(r.v));
  }
  // Bit 0 set where the record's doubles 1 to 3 are not all zero bits.
  [[gnu::always_inline]] static int nonzero_tails(const double* p) {
    std::uint64_t w[3];
    std::memcpy(w, p + 1, sizeof(w));
    return (w[0] | w[1] | w[2]) != 0;
  }
  [[gnu::always_inline]] static std::size_t append_lanes(std::uint32_t* out, std::size_t n,
                                                         int lanes, std::size_t first) {
    out[n] = static_cast<std::uint32_t>(first);
    return n + static_cast<std::size_t>(lanes & 1);
  }
};
template <>
struct LaneOf<double> {
  static constexpr int width = 1;
  using Move = Move1;
};

// A mask of one lane as the lane types' bits(); and the laws' scalar forms, found where
// the loops name them unqualified.
[[gnu::always_inline]] inline int bits(bool m) { return m ? 1 : 0; }
using law::min;
using law::select;

}  // namespace
}  // namespace edem::simd
