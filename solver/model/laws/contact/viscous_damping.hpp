// Damping slot `viscous`: the element-spring's normal dashpot, eta_en times the normal
// relative velocity, acting for as long as the elements overlap (which gives the exact
// linear-oscillator contact time and restitution).
#pragma once

#include <array>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct ViscousDamping {
  static constexpr bool kinematics = false;
  struct Params {
    double eta_en = 0;
  };
  static constexpr std::array<ParameterKey<Params>, 1> keys{{
      {.name = "eta_en",
       .kind = ParameterKey<Params>::Kind::Number,
       .number = &Params::eta_en,
       .unit = "N s/m",
       .doc = "element-spring normal dashpot",
       .rank = 2,
       .law = kLawLinear},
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
  template <class T, class N, class K, class W>
  static T force(const Coef<T>& c, const N&, const K& k, const W& w) {
    return w.cell(c.eta_n) * k.vn;
  }
  template <class N>
  static void stiffness(const Coef<double>& c, const N&, const PairScale&, PairStiffness& s) {
    s.normal.c = c.eta_n;
  }
  template <class P, class O>
  static bool damps(const P& m, const O&) {
    return m.eta_en > 0;
  }
};

}  // namespace edem::law
