// Relative motion of a pair at its common point c, which lies on the line of centres
// midway across the overlap (or gap). Both forces act at c, so the pair's moments
// balance exactly: angular momentum is conserved to round-off.
#pragma once

#include "core/geometry.hpp"
#include "core/lanes.hpp"

namespace edem {

// A pair's reduced radius R* = r_i r_j / (r_i + r_j) (a planar wall's pair: r_i alone).
template <class T>
[[gnu::always_inline]] inline T reduced_radius(const T& ri, const T& rj) {
  return ri * rj / (ri + rj);
}

namespace law {

// The frame of a pair of elements in number type T: n from i to j, the centre distance
// d, the lever arms li + lj = d, and the relative velocity of j's material point at c
// against i's, normal (vn, > 0 separating) and tangential (vt: 2-D along t = perp(n), so
// that a force -fn n + ft t on i at c turns i by li ft and j by lj ft; 3-D a vector).
// From the centres' offset dx = x_j - x_i (|dx|^2 = d2, which the loops screen with).
template <class T, int D>
struct Frame {
  V<T, D> n;
  T d, li, lj, vn;
  Tan<T, D> vt;
};
// The line of centres: its length d and unit direction n, from dx and d2 = |dx|^2.
// (Written into its destination: a Line copied into a Frame member by member went
// through memory, in 64-bit pieces, in GCC 12's vector loops: a fifth slower.)
template <class T, int D>
struct Line {
  T d;
  V<T, D> n;
};
template <class T, int D>
[[gnu::always_inline]] inline void line_into(const V<T, D>& dx, const T& d2, T& d, V<T, D>& n) {
  d = sqrt(d2);
  if constexpr (D == 2)
    n = dx / d;
  else
    n = dx * (T(1.0) / d);  // one division, not three
}
template <class T, int D>
[[gnu::always_inline]] inline Line<T, D> line_of(const V<T, D>& dx, const T& d2) {
  Line<T, D> l;
  line_into<T, D>(dx, d2, l.d, l.n);
  return l;
}
// The frame's geometry (n, d, li, lj), from dx and d2.
template <class T, int D>
[[gnu::always_inline]] inline Frame<T, D> frame_geometry(const V<T, D>& dx, const T& d2,
                                                         const T& ri, const T& rj) {
  Frame<T, D> f;
  line_into<T, D>(dx, d2, f.d, f.n);
  f.li = T(0.5) * (f.d + ri - rj);
  f.lj = f.d - f.li;
  return f;
}
// Its relative velocity, from dv = v_j - v_i and the spins W (2-D a number, 3-D a vector).
template <class T, int D, class W>
[[gnu::always_inline]] inline void relative_velocity(Frame<T, D>& f, const V<T, D>& dv, const W& wi,
                                                     const W& wj) {
  if constexpr (D == 2) {
    const V<T, 2> t(-f.n.y(), f.n.x());
    f.vn = dot(dv, f.n);
    f.vt = dot(dv, t) - (wj * f.lj + wi * f.li);
  } else {
    // w_j x (-l_j n) - w_i x (l_i n) = n x (l_i w_i + l_j w_j): one cross product.
    const V<T, 3> vrel = dv + cross(f.n, V<T, 3>(f.li * wi + f.lj * wj));
    f.vn = dot(vrel, f.n);
    f.vt = vrel - f.vn * f.n;
  }
}
template <class T, int D, class W>
[[gnu::always_inline]] inline Frame<T, D> frame_of(const V<T, D>& dx, const T& d2,
                                                   const V<T, D>& dv, const W& wi, const W& wj,
                                                   const T& ri, const T& rj) {
  Frame<T, D> f = frame_geometry<T, D>(dx, d2, ri, rj);
  relative_velocity(f, dv, wi, wj);
  return f;
}

// How a force on i at the common point (and its opposite on j) turns the two elements:
// 3-D, i by li n x F and j by lj n x F; 2-D, for F = -fn n + ft t, by li ft and lj ft
// (n x t = 1).
template <class T, int D>
struct Turns {
  Tan<T, D> i, j;
};
template <class T>
[[gnu::always_inline]] inline Turns<T, 3> turns_at_common_point(const Frame<T, 3>& f,
                                                                const V<T, 3>& on_i) {
  const V<T, 3> c = cross(f.n, on_i);
  return {V<T, 3>(f.li * c), V<T, 3>(f.lj * c)};
}
template <class T>
[[gnu::always_inline]] inline Turns<T, 2> turns_at_common_point(const Frame<T, 2>& f, const T& ft) {
  return {f.li * ft, f.lj * ft};
}

}  // namespace law

// The frame of the scalar code's vector forms (planar walls, bonds, outputs), with vt a
// vector in both dimensions.
template <int D>
struct PairFrame {
  Vec<D> n;       // unit normal from element i to element j (or from the wall to i)
  double d;       // centre distance
  double li, lj;  // lever arms |c - x_i|, |c - x_j|; li + lj = d
  double vn;      // normal relative velocity, > 0 when separating
  Vec<D> vt;      // tangential velocity of j's material point at c relative to i's
};

// Of two elements. 3-D: the loops' frame (law::frame_of). 2-D: the relative velocity as
// a vector, (v_j + w_j x (-l_j n)) - (v_i + w_i x (l_i n)), which rounds differently from
// the 2-D loops' along-t sum: what the bonds' dashpots and the outputs have always read.
template <int D>
inline PairFrame<D> pair_frame(const Vec<D>& xi, const Vec<D>& xj, const Vec<D>& vi,
                               const Vec<D>& vj, const Spin<D>& wi, const Spin<D>& wj, double ri,
                               double rj) {
  PairFrame<D> f;
  const Vec<D> dx = xj - xi;
  if constexpr (D == 3) {
    const auto g = law::frame_of<double, 3>(dx, dx.squaredNorm(), Vec<D>(vj - vi), wi, wj, ri, rj);
    f.n = g.n, f.d = g.d, f.li = g.li, f.lj = g.lj, f.vn = g.vn, f.vt = g.vt;
  } else {
    f.d = dx.norm();
    f.n = dx / f.d;
    f.li = 0.5 * (f.d + ri - rj);
    f.lj = f.d - f.li;
    const Vec<D> vrel =
        (vj + cross(wj, Vec<D>(-f.lj * f.n))) - (vi + cross(wi, Vec<D>(f.li * f.n)));
    f.vn = vrel.dot(f.n);
    f.vt = vrel - f.vn * f.n;
  }
  return f;
}

}  // namespace edem
