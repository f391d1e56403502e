// The number types the laws are written in. A law is a function template over its number
// type T: `double` in the scalar loops, the outputs and the critical step, and a lane type
// (W doubles, one pair or element a lane) in the vector loops (engine/simd/). One body
// serves both, so the vector loops hold no arithmetic of their own and each lane rounds
// as the scalar code does.
//
// What a law may use, for T and its mask type Mask<T> (bool for double):
// - + - * / and unary -, the comparisons < <= > >= == != (giving masks), masks' && || !;
// - sqrt, abs, max, min (std::max and std::min's order, so NaNs and signed zeros come out
//   as in the scalar code), copysign, select(m, a, b) (a where m holds, else b);
// - maybe(m): whether work needed only where m holds must be done at all. For one number
//   it is m (a branch: the scalar loops skip the slider's square root while sticking);
//   for lanes it is true (every lane computes, and a select keeps what m picks), so the
//   vector loops do not branch on data;
// - vectors V<T, D> (Eigen's for double, LaneVec for lanes: the scalar code keeps its
//   Eigen arithmetic and its bits), with dot, cross, squared_norm and select.
// No FMA anywhere (the AVX2 unit is compiled with -mno-fma -ffp-contract=off): a product
// and a sum fused would round differently from the scalar code.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

namespace edem::law {

// What a number type is: its mask and how many lanes it holds. A lane type specialises
// this beside its own definition.
template <class T>
struct Number;
template <>
struct Number<double> {
  using Mask = bool;
  static constexpr int width = 1;
};
template <class T>
using Mask = typename Number<T>::Mask;
template <class T>
inline constexpr bool is_lanes = Number<T>::width > 1;

// The scalar forms (a lane type's are found beside it by argument-dependent lookup).
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::abs(x); }
inline double max(double a, double b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }
inline double copysign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool maybe(bool m) { return m; }
inline bool any(bool m) { return m; }
inline bool all(bool m) { return m; }

// A D-vector of lanes: component k of every lane in one lane value. Named members, not
// an array, so that the compiler keeps each component in its register when a vector is
// copied (an array member is copied through memory, and read back in pieces).
template <class T, int D>
struct LaneVec;
template <class T>
struct LaneVec<T, 2> {
  T cx, cy;
  LaneVec() = default;
  LaneVec(T x, T y) : cx(x), cy(y) {}
  static LaneVec Zero() { return {T(0.0), T(0.0)}; }
  T x() const { return cx; }
  T y() const { return cy; }
  template <class F>
  static LaneVec map(F&& f) {
    return {f(0), f(1)};
  }
  T operator[](int k) const { return k == 0 ? cx : cy; }
};
template <class T>
struct LaneVec<T, 3> {
  T cx, cy, cz;
  LaneVec() = default;
  LaneVec(T x, T y, T z) : cx(x), cy(y), cz(z) {}
  static LaneVec Zero() { return {T(0.0), T(0.0), T(0.0)}; }
  T x() const { return cx; }
  T y() const { return cy; }
  T z() const { return cz; }
  template <class F>
  static LaneVec map(F&& f) {
    return {f(0), f(1), f(2)};
  }
  T operator[](int k) const { return k == 0 ? cx : k == 1 ? cy : cz; }
};

template <class T, int D>
LaneVec<T, D> operator+(const LaneVec<T, D>& a, const LaneVec<T, D>& b) {
  return LaneVec<T, D>::map([&](int k) { return a[k] + b[k]; });
}
template <class T, int D>
LaneVec<T, D> operator-(const LaneVec<T, D>& a, const LaneVec<T, D>& b) {
  return LaneVec<T, D>::map([&](int k) { return a[k] - b[k]; });
}
template <class T, int D>
LaneVec<T, D> operator-(const LaneVec<T, D>& a) {
  return LaneVec<T, D>::map([&](int k) { return -a[k]; });
}
template <class T, int D>
LaneVec<T, D> operator*(const T& s, const LaneVec<T, D>& a) {
  return LaneVec<T, D>::map([&](int k) { return s * a[k]; });
}
template <class T, int D>
LaneVec<T, D> operator*(const LaneVec<T, D>& a, const T& s) {
  return LaneVec<T, D>::map([&](int k) { return a[k] * s; });
}
template <class T, int D>
LaneVec<T, D> operator/(const LaneVec<T, D>& a, const T& s) {
  return LaneVec<T, D>::map([&](int k) { return a[k] / s; });
}
template <class T, int D>
LaneVec<T, D>& operator+=(LaneVec<T, D>& a, const LaneVec<T, D>& b) {
  return a = a + b;
}
// Eigen's sums: (a_x b_x + a_y b_y) + a_z b_z.
template <class T>
T dot(const LaneVec<T, 2>& a, const LaneVec<T, 2>& b) {
  return a.cx * b.cx + a.cy * b.cy;
}
template <class T>
T dot(const LaneVec<T, 3>& a, const LaneVec<T, 3>& b) {
  return (a.cx * b.cx + a.cy * b.cy) + a.cz * b.cz;
}
// Component by component as Eigen's cross.
template <class T>
LaneVec<T, 3> cross(const LaneVec<T, 3>& a, const LaneVec<T, 3>& b) {
  return {a.cy * b.cz - a.cz * b.cy, a.cz * b.cx - a.cx * b.cz, a.cx * b.cy - a.cy * b.cx};
}
template <class T, int D>
T squared_norm(const LaneVec<T, D>& a) {
  return dot(a, a);
}
template <class T, int D>
LaneVec<T, D> select(const Mask<T>& m, const LaneVec<T, D>& a, const LaneVec<T, D>& b) {
  return LaneVec<T, D>::map([&](int k) { return select(m, a[k], b[k]); });
}

// The vector type of a law in number type T: Eigen's for double, LaneVec for lanes.
template <class T, int D>
struct VecOf {
  using type = LaneVec<T, D>;
};
template <int D>
struct VecOf<double, D> {
  using type = Eigen::Matrix<double, D, 1>;
};
template <class T, int D>
using V = typename VecOf<T, D>::type;

// A mask that holds nowhere (a slot that never holds a spring).
template <class T>
Mask<T> never() {
  return T(0.0) != T(0.0);
}

// Eigen's vectors in the same vocabulary.
template <int D>
double dot(const Eigen::Matrix<double, D, 1>& a, const Eigen::Matrix<double, D, 1>& b) {
  return a.dot(b);
}
inline Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b);
}
template <int D>
double squared_norm(const Eigen::Matrix<double, D, 1>& a) {
  return a.squaredNorm();
}
template <int D>
Eigen::Matrix<double, D, 1> select(bool m, const Eigen::Matrix<double, D, 1>& a,
                                   const Eigen::Matrix<double, D, 1>& b) {
  return m ? a : b;
}

// An axial quantity (a spin, a moment, a turn): a number in 2-D (about the out-of-plane
// axis), a vector in 3-D (Dim<D>::Spin).
template <class T, int D>
using Axial = std::conditional_t<D == 2, T, V<T, 3>>;
// A contact's tangential quantities (its spring's history, relative velocity, force): a
// signed number along t = perp(n) = (-n_y, n_x) in 2-D, which turns with the pair, so its
// history needs no rotation step; a vector in the tangent plane in 3-D, turned into each
// step's plane.
template <class T, int D>
using Tan = std::conditional_t<D == 2, T, V<T, 3>>;

}  // namespace edem::law
