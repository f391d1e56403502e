// Tangential slot `coulomb`: the element-spring's incremental tangential spring k_es and
// dashpot eta_es, limited by a Coulomb slider mu F_n (Cundall-Strack). Its history is
// the spring's force: a signed number along t = perp(n) in 2-D, which turns with the
// pair; a vector in 3-D, turned into each step's tangent plane at its length.
#pragma once

#include <array>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/tangent_algebra.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct CoulombFriction {
  struct Params {
    double k_es = 0, eta_es = 0, mu = 0;
  };
  using Key = ParameterKey<Params>;
  static constexpr std::array<Key, 3> keys{{
      {.name = "k_es",
       .kind = Key::Kind::Number,
       .number = &Params::k_es,
       .unit = "N/m",
       .doc = "element-spring tangential stiffness (0: no tangential force)",
       .rank = 1,
       .law = kLawLinear},
      {.name = "eta_es",
       .kind = Key::Kind::Number,
       .number = &Params::eta_es,
       .unit = "N s/m",
       .doc =
           "element-spring tangential dashpot (none while sliding; within mu F_n with the spring)",
       .rank = 2,
       .law = kLawLinear},
      {.name = "mu",
       .kind = Key::Kind::Number,
       .number = &Params::mu,
       .doc = "contact friction coefficient of the Coulomb slider",
       .rank = 3},
  }};
  template <class T>
  struct Coef {
    T ks;      // N/m
    T eta_s;   // N s/m
    T mu;      // friction coefficient
    T inv_ks;  // 1 / k_es (0 without a tangential spring): no division per contact
  };
  template <class T, int D>
  struct History {
    Tan<T, D> ft;  // the spring's force on i; zero while not in contact
    static History zero() { return {TangentAlgebra<D>::template zero<T>()}; }
  };
  static Coef<double> between(const Params& a, const Params& b) {
    const double ks = 0.5 * (a.k_es + b.k_es);
    return {ks, 0.5 * (a.eta_es + b.eta_es), 0.5 * (a.mu + b.mu), ks > 0 ? 1 / ks : 0};
  }

  // The spring grows by k_es dt vt (weighted by the scheme's increment), from its history
  // turned into the tangent plane; past mu max(F_n, 0) the slider holds it at the limit
  // and there is no dashpot; below, the dashpot adds at most what the limit leaves. The slider
  // dissipates the work put into the spring over the step (by the trapezoid rule, as the integrator
  // applies it) less the change of its stored energy: (F_cap + F_before) . (F_trial - F_cap) / (2
  // k_es); zero while sticking.
  template <class T, int D, class W>
  [[gnu::always_inline]] static void evaluate(const Coef<T>& c, const ContactMotion<T, D>& k,
                                              const T& fn, const T& dt, const W& w,
                                              History<T, D>& h, ContactForce<T, D>& out) {
    using A = TangentAlgebra<D>;
    const T limit = c.mu * max(fn, T(0.0));
    const Tan<T, D> before = A::template turned<T>(h.ft, k.n);
    const Tan<T, D> trial = before + w.step(c.ks * dt) * k.vt_spring;
    out.slip = A::template exceeds<T>(trial, limit);
    Tan<T, D> capped = trial;
    out.slipped = T(0.0);
    if (maybe(out.slip)) {
      capped = A::template cap<T>(trial, limit);
      out.slipped = select(
          out.slip,
          A::template half_dot<T>(Tan<T, D>(capped + before), Tan<T, D>(trial - capped)) * c.inv_ks,
          T(0.0));
    }
    h.ft = select(out.slip, capped, trial);
    // Coulomb's inequality on the whole tangential force: the dashpot adds at most what
    // the limit leaves (at the onset of sliding, or with F_n <= 0, eta_es v_t alone can
    // be far above mu F_n), as the rolling and twisting slots cap theirs.
    out.dash_t = A::template within<T>(h.ft, Tan<T, D>(w.cell(c.eta_s) * k.vt), limit);
    out.ft = select(out.slip, h.ft, Tan<T, D>(h.ft + out.dash_t));
    out.stored_tangential = A::template half_dot<T>(h.ft, h.ft) * c.inv_ks;
  }

  // A contact lost: the spring's stored energy is released.
  template <class T, int D>
  static Mask<T> holds(const History<T, D>& h) {
    return TangentAlgebra<D>::template norm2<T>(h.ft) != T(0.0);
  }
  template <class T, int D>
  static T released(const Coef<T>& c, const History<T, D>& h) {
    return T(0.5) * TangentAlgebra<D>::template norm2<T>(h.ft) * c.inv_ks;
  }

  // For the couples' slots (twisting takes its coefficients from these).
  template <class T, int D>
  static void tangent(const Coef<T>& c, ContactForce<T, D>& out) {
    out.kt = c.ks, out.eta_t = c.eta_s;
  }

  // The tangential spring and dashpot (the slider only softens the contact).
  template <class N>
  static void stiffness(const Coef<double>& c, const N&, const PairScale&, PairStiffness& s) {
    s.shear = {c.ks, c.eta_s};
  }
  // (The twisting slot's dashpot follows this one: eta_tw = eta_es a^2 / 2.)
  template <class P, class O>
  static bool damps(const P& m, const O&) {
    return m.eta_es > 0;
  }
};

}  // namespace edem::law
