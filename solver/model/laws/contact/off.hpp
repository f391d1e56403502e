// The slots that are off: rolling and twisting resistance are not modelled yet (a disk or
// sphere rolls freely on its element-springs). Empty coefficients and histories, nothing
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
  struct Params {};
  static constexpr std::array<ParameterKey<Params>, 0> keys{};
  template <class T>
  struct Coef {};
  template <class T, int D>
  struct History {
    static History zero() { return {}; }
  };
  static Coef<double> between(const Params&, const Params&) { return {}; }
  template <class T, int D, class W>
  static void evaluate(const Coef<T>&, const ContactMotion<T, D>&, const T&, const T&, const W&,
                       History<T, D>&, ContactForce<T, D>&) {}
  static void stiffness(const Coef<double>&, PairStiffness&) {}
};
struct NoRolling : SlotOff<NoRolling> {};
struct NoTwisting : SlotOff<NoTwisting> {};

}  // namespace edem::law
