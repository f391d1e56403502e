// Damping slot `viscous`: the element-spring's normal dashpot, eta_en times the normal
// relative velocity, acting for as long as the elements overlap (which gives the exact
// linear-oscillator contact time and restitution).
#pragma once

#include <array>

#include "core/lanes.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct ViscousDamping {
  struct Params {
    double eta_en = 0;
  };
  static constexpr std::array<ParameterKey<Params>, 1> keys{{
      {.name = "eta_en",
       .kind = ParameterKey<Params>::Kind::Number,
       .number = &Params::eta_en,
       .unit = "N s/m",
       .doc = "element-spring normal dashpot",
       .rank = 2},
  }};
  template <class T>
  struct Coef {
    T eta_n;  // N s/m
  };
  static Coef<double> between(const Params& a, const Params& b) {
    return {0.5 * (a.eta_en + b.eta_en)};
  }
  // The dashpot's force, against the normal relative velocity vn (> 0 separating), with
  // the scheme's weight w (contact_model.hpp).
  template <class T, class W>
  static T force(const Coef<T>& c, const T& vn, const W& w) {
    return w.cell(c.eta_n) * vn;
  }
  static void stiffness(const Coef<double>& c, PairStiffness& s) { s.normal.c = c.eta_n; }
};

}  // namespace edem::law
