// Normal slot `linear`: the element-spring's normal spring (paper Sec. 2), k_en times the
// overlap, acting only in compression (the loops evaluate a pair only while it overlaps).
#pragma once

#include "core/lanes.hpp"
#include "model/scene.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct LinearNormal {
  template <class T>
  struct Coef {
    T kn;  // N/m
  };
  static Coef<double> between(const Material& a, const Material& b) {
    return {0.5 * (a.k_en + b.k_en)};
  }
  // The spring's force, compression positive, and its stored energy k_en overlap^2 / 2.
  template <class T>
  static T force(const Coef<T>& c, const T& overlap) {
    return c.kn * overlap;
  }
  template <class T>
  static T energy(const Coef<T>& c, const T& overlap) {
    return T(0.5) * c.kn * overlap * overlap;
  }
  static void stiffness(const Coef<double>& c, PairStiffness& s) { s.normal.k = c.kn; }
};

}  // namespace edem::law
