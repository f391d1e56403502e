// The tangential quantities' arithmetic in each dimension, shared by the slots that keep a
// spring in the tangent plane (the tangential spring, the rolling spring): 2-D a signed
// number along t = perp(n) (or about z), 3-D a vector turned into each step's plane.
#pragma once

#include "core/lanes.hpp"

namespace edem::law {

// The tangential quantities' arithmetic in each dimension, as the scalar code has summed
// it (the 2-D and 3-D forms of a product or a bound round differently, so each keeps its
// own): whether a spring force t exceeds `limit`, t held at the limit, half a dot product and a
// whole one, the squared magnitude, and the history moved into the current tangent plane.
template <int D>
struct TangentAlgebra;
template <>
struct TangentAlgebra<2> {
  template <class T>
  static Mask<T> exceeds(const T& t, const T& limit) {
    return abs(t) > limit;
  }
  template <class T>
  static T cap(const T& t, const T& limit) {
    return copysign(limit, t);
  }
  // A dashpot's share `dash` beside a spring held within `limit` (|spring| <= limit): at
  // most what the limit leaves, so that |spring + dash| <= limit (to round-off).
  template <class T>
  [[gnu::always_inline]] static T within(const T& spring, const T& dash, const T& limit) {
    const T total = spring + dash;
    return select(abs(total) > limit, T(copysign(limit, total) - spring), dash);
  }
  template <class T>
  static T half_dot(const T& a, const T& b) {
    return T(0.5) * a * b;
  }
  template <class T>
  static T inner(const T& a, const T& b) {
    return a * b;
  }
  template <class T>
  static T norm2(const T& a) {
    return a * a;
  }
  template <class T, class N>
  static T turned(const T& ft, const N&) {
    return ft;
  }
  template <class T>
  static T zero() {
    return T(0.0);
  }
};
template <>
struct TangentAlgebra<3> {
  template <class T>
  static Mask<T> exceeds(const V<T, 3>& t, const T& limit) {
    return squared_norm(t) > limit * limit;
  }
  // The spring held at the limit, along itself: only ever taken past the limit, where
  // |t| > limit >= 0.
  template <class T>
  [[gnu::always_inline]] static V<T, 3> cap(const V<T, 3>& t, const T& limit) {
    return t * (limit / sqrt(squared_norm(t)));
  }
  // As in 2-D: the total capped along itself (3-D: at a total of zero nothing exceeds).
  template <class T>
  [[gnu::always_inline]] static V<T, 3> within(const V<T, 3>& spring, const V<T, 3>& dash,
                                               const T& limit) {
    const V<T, 3> total = spring + dash;
    const Mask<T> over = exceeds<T>(total, limit);
    if (!maybe(over)) return dash;
    return select(over, V<T, 3>(cap<T>(total, limit) - spring), dash);
  }
  template <class T>
  static T half_dot(const V<T, 3>& a, const V<T, 3>& b) {
    return T(0.5) * dot(a, b);
  }
  template <class T>
  static T inner(const V<T, 3>& a, const V<T, 3>& b) {
    return law::dot(a, b);
  }
  template <class T>
  static T norm2(const V<T, 3>& a) {
    return squared_norm(a);
  }
  // The pair has turned since the last step: the history's normal part dropped and its
  // magnitude kept (zero stays zero; a history along the normal becomes zero).
  template <class T>
  [[gnu::always_inline]] static V<T, 3> turned(const V<T, 3>& ft, const V<T, 3>& n) {
    const T before = squared_norm(ft);
    if (!maybe(before != T(0.0))) return ft;
    const V<T, 3> projected = ft - dot(ft, n) * n;
    const T after = squared_norm(projected);
    const V<T, 3> zero = V<T, 3>::Zero();
    const V<T, 3> scaled = projected * sqrt(before / after);
    return select(before == T(0.0), ft, select(after == T(0.0), zero, scaled));
  }
  template <class T>
  static V<T, 3> zero() {
    return V<T, 3>::Zero();
  }
};

}  // namespace edem::law
