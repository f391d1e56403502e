// The slots that are off: no rolling or twisting resistance (a disk or sphere rolls freely
// on its element-springs, as in the paper). Empty coefficients and histories, nothing
// evaluated: a model with them compiles to the loops without them.
#pragma once

#include <array>

#include "core/lanes.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

template <class T, int D>
struct ContactMotion;
template <class T, int D>
struct ContactForce;

// Distinct per slot (the tag), so that two slots off take no room in a history or a
// table of coefficients ([[no_unique_address]] members of one type could not overlap).
template <class Tag>
struct SlotOff {
  static constexpr bool couples = false;
  struct Params {};
  static constexpr std::array<ParameterKey<Params>, 0> keys{};
  template <class T>
  struct Coef {};
  template <class T, int D>
  struct History {
    static History zero() { return {}; }
  };
  template <class P, class O>
  static Coef<double> between(const P&, const P&, const O&) {
    return {};
  }
  template <class T, int D, class W>
  static void evaluate(const Coef<T>&, const ContactMotion<T, D>&, const T&, const T&, const W&,
                       History<T, D>&, ContactForce<T, D>&) {}
  template <class... A>
  static void stiffness(const A&...) {}
  // Whether a material's contacts have this slot's dashpot (ContactModel::damped).
  template <class P, class O>
  static bool damps(const P&, const O&) {
    return false;
  }
  template <class T, int D>
  static Mask<T> holds(const History<T, D>&) {
    return never<T>();
  }
  template <class T, int D>
  static T released(const History<T, D>&) {
    return T(0.0);
  }
};
struct NoRolling : SlotOff<NoRolling> {};
struct NoTwisting : SlotOff<NoTwisting> {};
struct NoAdhesion : SlotOff<NoAdhesion> {};

}  // namespace edem::law
