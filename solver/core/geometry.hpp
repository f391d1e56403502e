// Dimension traits: everything in the core is templated on D so that 3-D spheres
// (quaternion rotation, vector spin) can be added without touching the step loop.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace edem {

template <int D>
struct Dim;

// 2-D: circular elements of unit thickness; rotation and spin are scalars (out of plane).
template <>
struct Dim<2> {
  using Vec = Eigen::Vector2d;
  using Spin = double;
  using Rotation = double;
  // A contact's tangential spring: signed force along the tangent perp(n) = (-n_y, n_x),
  // which turns with the pair, so its history needs no rotation step.
  using Tangent = double;
  static double mass(double rho, double r) { return rho * std::numbers::pi * r * r; }
  static double inertia(double m, double r) { return 0.5 * m * r * r; }
};

// 3-D: spheres. Orientation is a unit quaternion; spin a vector in the world frame (a
// sphere's inertia is isotropic, so dw/dt = M / I there, with no gyroscopic term).
template <>
struct Dim<3> {
  using Vec = Eigen::Vector3d;
  using Spin = Eigen::Vector3d;
  using Rotation = Eigen::Quaterniond;
  using Tangent = Eigen::Vector3d;  // rotated into each step's tangent plane
  static double mass(double rho, double r) {
    return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  static double inertia(double m, double r) { return 0.4 * m * r * r; }
};

template <int D>
using Vec = typename Dim<D>::Vec;
template <int D>
using Spin = typename Dim<D>::Spin;
template <int D>
using Tangent = typename Dim<D>::Tangent;
template <int D>
using Rotation = typename Dim<D>::Rotation;

// r x f: a scalar moment in 2-D.
inline double cross(const Eigen::Vector2d& r, const Eigen::Vector2d& f) {
  return r.x() * f.y() - r.y() * f.x();
}
// w x r: velocity of a point at offset r on a body spinning at w (2-D).
inline Eigen::Vector2d cross(double w, const Eigen::Vector2d& r) { return {-w * r.y(), w * r.x()}; }
inline Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b);
}

inline double spin_dot(double a, double b) { return a * b; }
inline double spin_dot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b); }

template <int D>
Spin<D> zero_spin() {
  if constexpr (D == 2)
    return 0.0;
  else
    return Spin<D>::Zero();
}

template <int D>
Tangent<D> zero_tangent() {
  if constexpr (D == 2)
    return 0.0;
  else
    return Tangent<D>::Zero();
}
template <int D>
Rotation<D> identity_rotation() {
  if constexpr (D == 2)
    return 0.0;
  else
    return Rotation<D>::Identity();
}

// An element's orientation after turning at spin w (world frame) for dt. 2-D: the angle
// grows by w dt. 3-D: q <- exp(w dt / 2) q, the exact rotation by the angle |w| dt about
// w, renormalised so that round-off does not shrink or grow q.
inline void advance_rotation(double& a, double w, double dt) { a += dt * w; }
inline void advance_rotation(Eigen::Quaterniond& q, const Eigen::Vector3d& w, double dt) {
  const double a2 = w.squaredNorm() * dt * dt;  // the turn's angle, squared
  if (a2 == 0) return;
  // exp(w dt / 2) = (cos(a / 2), sin(a / 2) / a  w dt). A step turns an element by far
  // less than 1/64 rad, where the series to a^4 are exact to round-off (the first terms
  // left out, a^6 / 46080 and a^6 / 322560, are below 1e-15 of the leading ones); beyond,
  // the library's sincos.
  double c, s;  // cos(a / 2), sin(a / 2) / a
  if (a2 < 1.0 / 4096) {
    // By the reciprocals, as products: a division per term is most of this function's
    // time, and the constants' rounding is 1e-16 of terms that are themselves < 1e-4.
    constexpr double k48 = 1.0 / 48, k24 = 1.0 / 24, k80 = 1.0 / 80;
    c = 1 - a2 * 0.125 * (1 - a2 * k48);
    s = 0.5 * (1 - a2 * k24 * (1 - a2 * k80));
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(0.5 * a), s = std::sin(0.5 * a) / a;
  }
  const Eigen::Vector3d v = (s * dt) * w;
  // q <- (c, v) q, written out so that its sums have one order (the vector element pass,
  // simd_kernels.hpp, repeats it lane by lane): (c q_w - v . q_v, c q_v + q_w v + v x q_v).
  const double qx = q.x(), qy = q.y(), qz = q.z(), qw = q.w();
  const double nw = c * qw - ((v.x() * qx + v.y() * qy) + v.z() * qz);
  const double nx = (c * qx + qw * v.x()) + (v.y() * qz - v.z() * qy);
  const double ny = (c * qy + qw * v.y()) + (v.z() * qx - v.x() * qz);
  const double nz = (c * qz + qw * v.z()) + (v.x() * qy - v.y() * qx);
  // Renormalised by the first-order step towards |q| = 1, (3 - |q|^2) / 2: |q|^2 is 1 to
  // round-off, so this is exact to round-off without a square root.
  const double r = 0.5 * (3 - ((nx * nx + ny * ny) + (nz * nz + nw * nw)));
  q = Eigen::Quaterniond(nw * r, nx * r, ny * r, nz * r);
}

// a reduced to [-pi, pi]. remainder(a, 2 pi) is a itself for |a| < pi (the quotient
// rounds to 0), the common case: the library call is made only beyond.
inline double wrap_angle(double a) {
  return std::abs(a) < std::numbers::pi ? a : std::remainder(a, 2 * std::numbers::pi);
}

inline double norm2(double a) { return a * a; }
inline double norm2(const Eigen::Vector3d& a) { return a.squaredNorm(); }

// Keep an incremental tangential force in the current tangent plane (the pair has
// rotated since the last step): drop its normal part and keep its magnitude.
template <class V>
[[gnu::always_inline]] inline V rotate_into_tangent_plane(const V& ft, const V& n) {
  const double before = ft.squaredNorm();
  if (before == 0.0) return ft;
  V projected = ft - ft.dot(n) * n;
  const double after = projected.squaredNorm();
  if (after == 0.0) return V::Zero();
  return projected * std::sqrt(before / after);
}

}  // namespace edem
