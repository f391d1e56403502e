// Adhesion slot `adhesion`: an attraction between elements in contact, for fine, dry or
// wet powders, on the Hertz contact (contact_law.normal: hertz), in two forms
// (contact_law.adhesion):
// - `dmt` (Derjaguin, Muller & Toporov 1975): a constant pull 2 pi gamma R* while the
//   elements overlap, gamma the surface energy per unit area (J/m^2; of a pair, the mean
//   of its materials'). The pull-off force is 2 pi gamma R*: the most tension a contact
//   holds (Johnson, Contact Mechanics, 1985; as LAMMPS's `dmt` normal model takes it);
// - `sjkr` (the simplified JKR of LIGGGHTS' cohesion model `sjkr`): a pull k_c A
//   proportional to the contact area A = pi a^2 = pi R* delta of the Hertz contact,
//   k_c the cohesion energy density (Pa), so the pull grows from zero as the contact
//   loads.
// Both act only while the elements overlap, and each is the gradient of a potential of
// the overlap alone, -2 pi gamma R* delta and -k_c pi R* delta^2 / 2, which the ledger books
// with the normal spring's energy: without dashpots a loading and unloading cycle returns
// what it took (no hysteresis, unlike JKR's). The pull lowers the normal force the
// slider's limit mu max(F_n, 0) reads.
#pragma once

#include <array>
#include <numbers>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct Adhesion {
  static constexpr bool couples = false;
  static constexpr bool kinematics = true;  // reads R*
  struct Params {
    double gamma = 0, k_c = 0;
  };
  using Key = ParameterKey<Params>;
  static constexpr std::array<Key, 2> keys{{
      {.name = "gamma",
       .kind = Key::Kind::Number,
       .number = &Params::gamma,
       .unit = "J/m^2",
       .doc = "surface energy per unit area: DMT's pull 2 pi gamma R* (adhesion: dmt)",
       .rank = 4,
       .law = kLawAdhesion},
      {.name = "k_c",
       .kind = Key::Kind::Number,
       .number = &Params::k_c,
       .unit = "Pa",
       .doc = "cohesion energy density: the simplified JKR pull k_c pi R* delta (adhesion: sjkr)",
       .rank = 4,
       .law = kLawAdhesion},
  }};
  template <class T>
  struct Coef {
    T kind;  // 0 off, 1 dmt, 2 sjkr (the scene's: the same in every lane)
    T gamma, k_c;
  };
  template <class P>
  static Coef<double> between(const P& a, const P& b, const LawOptions& o) {
    const double kind = o.adhesion == LawOptions::Adhesion::Dmt    ? 1
                        : o.adhesion == LawOptions::Adhesion::Sjkr ? 2
                                                                   : 0;
    return {kind, 0.5 * (a.gamma + b.gamma), 0.5 * (a.k_c + b.k_c)};
  }
  // The pull (>= 0, toward each other) at the motion's overlap, and its potential.
  template <class T, class K>
  [[gnu::always_inline]] static T force(const Coef<T>& c, const K& k) {
    const T d = max(k.overlap, T(0.0));
    const T dmt = T(2.0 * std::numbers::pi) * c.gamma * k.r_eff;
    const T sjkr = T(std::numbers::pi) * c.k_c * k.r_eff * d;
    return select(k.overlap > T(0.0), select(c.kind == T(1.0), dmt, sjkr), T(0.0));
  }
  template <class T, class K>
  [[gnu::always_inline]] static T energy(const Coef<T>& c, const K& k) {
    const T d = max(k.overlap, T(0.0));
    const T dmt = T(2.0 * std::numbers::pi) * c.gamma * k.r_eff * d;
    const T sjkr = T(0.5 * std::numbers::pi) * c.k_c * k.r_eff * d * d;
    return -select(c.kind == T(1.0), dmt, sjkr);
  }
  template <class P, class O>
  static bool damps(const P&, const O&) {
    return false;
  }
  // No mode of its own: DMT's pull is constant, and the simplified JKR's softens the
  // contact (a negative stiffness -k_c pi R*), so the spring's bound stands.
  template <class... A>
  static void stiffness(const A&...) {}
};

}  // namespace edem::law
