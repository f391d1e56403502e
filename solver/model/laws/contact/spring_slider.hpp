// A spring whose stiffness follows the contact (Mindlin's tangential spring, the rolling
// spring on a Hertz contact, the twisting spring), limited by a slider: one step of it, in
// the tangent-algebra of its dimension (tangent_algebra.hpp). Its history is the spring's
// force (or couple) s and the stiffness k it was last evaluated with.
//
// The ledger stays exact as k changes: with k falling (the contact unloading) s is scaled
// by k_now / k_before, as LAMMPS's `mindlin_rescale` does, so that a spring cannot give
// back energy it was never given; with k rising s is kept. Either way the energy the
// spring holds, s^2 / (2 k), falls, and the fall is booked as dissipated. The step's
// increment then follows the linear spring's booking (coulomb_friction.hpp): the slider
// dissipates (s_cap + s_before) . (s_trial - s_cap) / (2 k).
#pragma once

#include "core/lanes.hpp"
#include "model/laws/contact/tangent_algebra.hpp"

namespace edem::law {

template <class S, class T>
struct SpringHistory {
  S s;  // the spring's force (or couple) on i
  T k;  // the stiffness it was last evaluated with (0: none held)
};

template <int Dim>
struct SpringSlider {
  // What one step gives: the spring now, whether it slipped, and the energy it held
  // that was lost this step (softening and slip) and that it holds now.
  template <class S, class T>
  struct Step {
    Mask<T> slip;
    T lost, stored;
  };
  // `n` the contact normal (3-D: s is turned into its plane), `increment` the trial
  // change of s this step (k dt times the rate), `limit` the slider's (>= 0). Written for
  // one number or lanes (core/lanes.hpp): each branch is a select of the scalar branch's
  // values, taken only where some lane needs it (maybe), so a lane rounds as one number.
  template <class S, class T, class N>
  [[gnu::always_inline]] static Step<S, T> advance(SpringHistory<S, T>& h, const N& n, const T& k,
                                                   const S& increment, const T& limit) {
    using A = TangentAlgebra<Dim>;
    S before = A::template turned<T>(h.s, n);
    T lost = T(0.0);
    const Mask<T> held_before = h.k > T(0.0);
    if (maybe(held_before)) {
      const T held = A::template half_dot<T>(before, before) / h.k;
      before = select(held_before && k < h.k, S(before * (k / h.k)), before);
      const T kept = select(k > T(0.0), T(A::template half_dot<T>(before, before) / k), T(0.0));
      lost = select(held_before, T(held - kept), lost);
    }
    const Mask<T> live = k > T(0.0);
    Step<S, T> out{live, lost, T(0.0)};  // slip: false where the spring is gone, set below
    const S zero = A::template zero<T>();
    if (!maybe(live)) {
      h = {zero, T(0.0)};
      return out;
    }
    const S trial = S(before + increment);
    out.slip = A::template exceeds<T>(trial, limit) && live;
    S now = trial;
    if (maybe(out.slip)) {
      now = select(out.slip, S(A::template cap<T>(trial, limit)), trial);
      const T slipped = A::template half_dot<T>(S(now + before), S(trial - now)) / k;
      out.lost = select(out.slip, T(out.lost + slipped), out.lost);
    }
    h = {select(live, now, zero), select(live, k, T(0.0))};
    out.stored = select(live, T(A::template half_dot<T>(now, now) / k), T(0.0));
    return out;
  }
  template <class S, class T>
  static Mask<T> holds(const SpringHistory<S, T>& h) {
    return h.k > T(0.0);
  }
  template <class S, class T>
  static T released(const SpringHistory<S, T>& h) {
    return select(h.k > T(0.0), T(TangentAlgebra<Dim>::template half_dot<T>(h.s, h.s) / h.k),
                  T(0.0));
  }
};

}  // namespace edem::law
