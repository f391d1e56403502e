// Twisting slot `marshall` (3-D): a spring, a dashpot and a slider about the contact
// normal against the relative spin (omega_i - omega_j) . n, with the coefficients that
// Marshall (2009, J. Comput. Phys. 228) derives from the tangential ones and the contact
// radius a = sqrt(R* delta), as LAMMPS's `twisting marshall` takes them:
//   k_tw = k_t a^2 / 2, eta_tw = eta_t a^2 / 2, limit (2/3) a mu |F_n|.
// The dashpot is off while the spring is at the limit, and adds at most what the limit
// leaves. 2-D has no twisting: the slot is
// empty there (a 2-D scene that asks for it is an error).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/spring_slider.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct TwistingResistance {
  static constexpr bool couples = true;
  struct Params {};
  static constexpr std::array<ParameterKey<Params>, 0> keys{};
  template <class T>
  struct Coef {
    T on, mu;
  };
  template <class T>
  struct Twist {
    SpringHistory<T, T> spring;  // the couple about n on i, and its stiffness
    static Twist zero() { return {{T(0.0), T(0.0)}}; }
  };
  template <class T>
  struct None {
    static None zero() { return {}; }
  };
  template <class T, int D>
  using History = std::conditional_t<D == 3, Twist<T>, None<T>>;

  template <class P>
  static Coef<double> between(const P& a, const P& b, const LawOptions& o) {
    return {o.twisting ? 1.0 : 0.0, 0.5 * (a.mu + b.mu)};
  }
  // Marshall's k_tw = k_t a^2 / 2 (and eta_tw = eta_t a^2 / 2), from the squared contact
  // radius a2.
  template <class T>
  static T from_tangential(const T& tangential, const T& a2) {
    return T(0.5) * tangential * a2;
  }
  template <class T, int D, class W>
  [[gnu::always_inline]] static void evaluate(const Coef<T>& c, const ContactMotion<T, D>& k,
                                              const T& fn, const T& dt, const W& w,
                                              History<T, D>& h, ContactForce<T, D>& out) {
    if constexpr (D == 3) {
      // On or off is the scene's (the same in every lane).
      if (all(c.on == T(0.0))) return;
      const T a2 = out.a * out.a;
      const T k_tw = from_tangential(out.kt, a2), eta_tw = from_tangential(out.eta_t, a2);
      const T spin = dot(k.w_rel, k.n), spring_spin = dot(k.w_spring, k.n);
      const T limit = T(2.0 / 3.0) * out.a * c.mu * max(fn, T(0.0));
      const auto s =
          SpringSlider<2>::advance(h.spring, k.n, k_tw, T(-w.step(k_tw * dt) * spring_spin), limit);
      T m = h.spring.s;
      const Mask<T> sticks = !s.slip;
      if (maybe(sticks)) {
        // At most what the limit leaves, as the rolling dashpot (rolling_resistance.hpp).
        const T dash = TangentAlgebra<2>::within<T>(m, T(-w.cell(eta_tw) * spin), limit);
        m = select(sticks, T(m + dash), m);
        out.dash_couple = select(sticks, V<T, 3>(out.dash_couple + dash * k.n), out.dash_couple);
        out.twisting_lost =
            select(sticks, T(out.twisting_lost - dash * spin * dt), out.twisting_lost);
      }
      out.couple = V<T, 3>(out.couple + m * k.n);
      out.stored_couple += s.stored;
      out.couple_slipped += s.lost;
      out.twisting_lost += s.lost;
    }
  }
  template <class T, int D>
  static Mask<T> holds(const History<T, D>& h) {
    if constexpr (D == 3)
      return SpringSlider<2>::holds(h.spring);
    else
      return never<T>();
  }
  template <class T, int D>
  static T released(const History<T, D>& h) {
    if constexpr (D == 3)
      return SpringSlider<2>::released(h.spring);
    else
      return T(0.0);
  }
  // Its dashpot is the tangential one's, scaled (from_tangential): that slot says.
  template <class P>
  static bool damps(const P&, const LawOptions&) {
    return false;
  }
  // The twisting mode at the scale's contact radius.
  template <class C>
  static void stiffness(const Coef<double>& c, const C&, const PairScale& p, PairStiffness& s) {
    if (c.on == 0) return;
    const double a2 = p.r_eff * p.overlap;
    s.twist = {from_tangential(s.shear.k, a2), from_tangential(s.shear.c, a2)};
  }
};

}  // namespace edem::law
