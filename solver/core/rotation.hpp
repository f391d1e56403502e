// An element's orientation and its turn over a step, in number type T (core/lanes.hpp):
// the scalar code (geometry.hpp's advance_rotation) and the vector element pass run it.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <type_traits>

#include "core/lanes.hpp"

namespace edem::law {

// An element's orientation (2-D an angle; 3-D a unit quaternion: Eigen's for doubles, its
// four components a lane each for lanes, constructed (w, x, y, z) as Eigen's).
template <class T>
struct LaneQuat {
  T qw, qx, qy, qz;
  LaneQuat() = default;
  LaneQuat(T w, T x, T y, T z) : qw(w), qx(x), qy(y), qz(z) {}
  T w() const { return qw; }
  T x() const { return qx; }
  T y() const { return qy; }
  T z() const { return qz; }
};
template <class T, int D>
struct OrientationOf {
  using type = std::conditional_t<D == 2, T, LaneQuat<T>>;
};
template <>
struct OrientationOf<double, 3> {
  using type = Eigen::Quaterniond;
};
template <class T, int D>
using Orientation = typename OrientationOf<T, D>::type;

// The orientation after turning at spin w (world frame) for dt. 2-D: the angle grows by
// w dt. 3-D: q <- exp(w dt / 2) q, the exact rotation by the angle |w| dt about w,
// renormalised so that round-off does not shrink or grow q. A step turns an element by
// far less than 1/64 rad, where the series to a^4 are exact to round-off (the first terms
// left out, a^6 / 46080 and a^6 / 322560, are below 1e-15 of the leading ones); beyond,
// on doubles, the library's sincos. Returns whether every lane was within the series (a
// lane type leaves the others wrong: its loop takes them on doubles).
template <class T>
[[gnu::always_inline]] inline Mask<T> advance_rotation(T& a, const T& w, const T& dt) {
  a = a + dt * w;
  return T(0.0) == T(0.0);
}
template <class T>
[[gnu::always_inline]] inline Mask<T> advance_rotation(Orientation<T, 3>& q, const V<T, 3>& w,
                                                       const T& dt) {
  const T a2 = squared_norm(w) * dt * dt;  // the turn's angle, squared
  const Mask<T> still = a2 == T(0.0);
  const Mask<T> in_series = still || a2 < T(1.0 / 4096);
  if constexpr (!is_lanes<T>)
    if (still) return true;
  T c, s;  // cos(a / 2), sin(a / 2) / a
  if (all(in_series)) {
    // By the reciprocals, as products: a division per term is most of this function's
    // time, and the constants' rounding is 1e-16 of terms that are themselves < 1e-4.
    c = T(1.0) - a2 * T(0.125) * (T(1.0) - a2 * T(1.0 / 48));
    s = T(0.5) * (T(1.0) - a2 * T(1.0 / 24) * (T(1.0) - a2 * T(1.0 / 80)));
  } else if constexpr (is_lanes<T>) {
    return in_series;
  } else {
    const T angle = sqrt(a2);
    c = std::cos(0.5 * angle), s = std::sin(0.5 * angle) / angle;
  }
  const V<T, 3> v = (s * dt) * w;
  // q <- (c, v) q, written out so that its sums have one order:
  // (c q_w - v . q_v, c q_v + q_w v + v x q_v).
  const T qx = q.x(), qy = q.y(), qz = q.z(), qw = q.w();
  const T nw = c * qw - ((v.x() * qx + v.y() * qy) + v.z() * qz);
  const T nx = (c * qx + qw * v.x()) + (v.y() * qz - v.z() * qy);
  const T ny = (c * qy + qw * v.y()) + (v.z() * qx - v.x() * qz);
  const T nz = (c * qz + qw * v.z()) + (v.x() * qy - v.y() * qx);
  // Renormalised by the first-order step towards |q| = 1, (3 - |q|^2) / 2: |q|^2 is 1 to
  // round-off, so this is exact to round-off without a square root.
  const T r = T(0.5) * (T(3.0) - ((nx * nx + ny * ny) + (nz * nz + nw * nw)));
  if constexpr (is_lanes<T>) {
    // A lane that does not turn keeps its quaternion.
    q = {select(still, qw, nw * r), select(still, qx, nx * r), select(still, qy, ny * r),
         select(still, qz, nz * r)};
  } else {
    q = Eigen::Quaterniond(nw * r, nx * r, ny * r, nz * r);
  }
  return in_series;
}

}  // namespace edem::law
