// Dimension traits: everything in the core is templated on D so that 3-D spheres
// (quaternion rotation, vector spin) can be added without touching the step loop.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/rotation.hpp"

namespace edem {

template <int D>
struct Dim;

// 2-D: circular elements of unit thickness; rotation and spin are scalars (out of plane).
template <>
struct Dim<2> {
  using Vec = Eigen::Vector2d;
  using Spin = double;
  using Rotation = double;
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
Rotation<D> identity_rotation() {
  if constexpr (D == 2)
    return 0.0;
  else
    return Rotation<D>::Identity();
}

// An element's orientation after turning at spin w (world frame) for dt (rotation.hpp).
inline void advance_rotation(double& a, double w, double dt) {
  law::advance_rotation<double>(a, w, dt);
}
inline void advance_rotation(Eigen::Quaterniond& q, const Eigen::Vector3d& w, double dt) {
  law::advance_rotation<double>(q, w, dt);
}

// a reduced to [-pi, pi]. remainder(a, 2 pi) is a itself for |a| < pi (the quotient
// rounds to 0), the common case: the library call is made only beyond.
inline double wrap_angle(double a) {
  return std::abs(a) < std::numbers::pi ? a : std::remainder(a, 2 * std::numbers::pi);
}

inline double norm2(double a) { return a * a; }
inline double norm2(const Eigen::Vector3d& a) { return a.squaredNorm(); }

}  // namespace edem
