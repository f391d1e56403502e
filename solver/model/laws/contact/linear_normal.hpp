// Normal slot `linear`: the element-spring's normal spring (paper Sec. 2), k_en times the
// overlap, acting only in compression (the loops evaluate a pair only while it overlaps).
#pragma once

#include <array>

#include "core/lanes.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct LinearNormal {
  struct Params {
    double k_en = 0;
  };
  static constexpr std::array<ParameterKey<Params>, 1> keys{{
      {.name = "k_en",
       .kind = ParameterKey<Params>::Kind::Number,
       .number = &Params::k_en,
       .required = true,
       .above_min = true,
       .unit = "N/m",
       .doc = "element-spring normal stiffness",
       .rank = 1},
  }};
  template <class T>
  struct Coef {
    T kn;  // N/m
  };
  static Coef<double> between(const Params& a, const Params& b) {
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
