// Rolling slot `rolling`: a couple against the relative rolling of a pair, at every
// element-spring (element pairs, wall elements, planar walls), 2-D and 3-D. The relative
// rolling rate is omega_r = omega_i - omega_j (3-D: its part across the normal n), which
// a rigid motion of the pair leaves zero (Ai, Chen, Rotter & Ooi 2011, Powder Technol.
// 206, 269). Two forms (contact_law.rolling):
// - `elastic_plastic`, Ai's type C: a spring M_k, incremented by -k_r omega_r dt and held
//   at the plastic limit mu_r R* |F_n|, with k_r = k_r_factor k_n mu_r^2 R*^2 (Ai's
//   eq. 24, factor 2.25; k_n the normal spring's tangent stiffness), and a dashpot
//   -C_r omega_r, C_r = eta_r 2 sqrt(I_r k_r), off while the spring is at the limit and
//   limited to what the limit leaves (spring and dashpot together stay within it).
//   History: the spring's couple and the stiffness it last had (spring_slider.hpp).
// - `constant`, Ai's type A: -mu_r R* |F_n| omega_r / |omega_r|, booked as a dashpot
//   (it does negative work while the pair rolls; at rest it chatters, as type A does).
// The couple on i is M; on j, -M.
#pragma once

#include <array>
#include <cmath>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/spring_slider.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

struct RollingResistance {
  static constexpr bool couples = true;
  struct Params {
    double mu_r = 0, k_r_factor = 2.25, eta_r = 0.3;
  };
  using Key = ParameterKey<Params>;
  static constexpr std::array<Key, 3> keys{{
      {.name = "k_r_factor",
       .kind = Key::Kind::Number,
       .number = &Params::k_r_factor,
       .above_min = true,
       .doc = "rolling stiffness k_r = k_r_factor k_n mu_r^2 R*^2 (Ai et al. 2011: 2.25)",
       .rank = 1,
       .law = kLawRolling},
      {.name = "eta_r",
       .kind = Key::Kind::Number,
       .number = &Params::eta_r,
       .doc = "rolling dashpot as a fraction of its critical 2 sqrt(I_r k_r) (Ai et al.: 0.3)",
       .rank = 2,
       .law = kLawRolling},
      {.name = "mu_r",
       .kind = Key::Kind::Number,
       .number = &Params::mu_r,
       .doc = "rolling friction: the limit couple is mu_r R* F_n",
       .rank = 3,
       .law = kLawRolling},
  }};
  template <class T>
  struct Coef {
    T kind;  // 0 off, 1 constant (type A), 2 elastic-plastic (type C)
    T mu_r, k_factor, eta_r;
  };
  template <class T, int D>
  struct History {
    SpringHistory<Tan<T, D>, T> spring;
    static History zero() { return {{TangentAlgebra<D>::template zero<T>(), T(0.0)}}; }
  };
  template <class P>
  static Coef<double> between(const P& a, const P& b, const LawOptions& o) {
    const double kind = o.rolling == LawOptions::Rolling::Constant         ? 1
                        : o.rolling == LawOptions::Rolling::ElasticPlastic ? 2
                                                                           : 0;
    return {kind, 0.5 * (a.mu_r + b.mu_r), 0.5 * (a.k_r_factor + b.k_r_factor),
            0.5 * (a.eta_r + b.eta_r)};
  }
  // Ai's k_r = k_r_factor k_n mu_r^2 R*^2, from the normal spring's stiffness k_n.
  template <class T>
  static T spring_stiffness(const Coef<T>& c, const T& kn, const T& r_eff) {
    return c.k_factor * kn * c.mu_r * c.mu_r * r_eff * r_eff;
  }
  // The rolling part of a relative spin w = omega_i - omega_j.
  template <class T, int D>
  static Tan<T, D> rolling_rate(const Tan<T, D>& w, const V<T, D>& n) {
    if constexpr (D == 2)
      return w;
    else
      return Tan<T, D>(w - dot(w, n) * n);
  }
  // One number or lanes (core/lanes.hpp). The form (`kind`) is the scene's, the same in
  // every lane; mu_r is the pair's, so a lane without rolling friction is masked (`on`).
  template <class T, int D, class W>
  [[gnu::always_inline]] static void evaluate(const Coef<T>& c, const ContactMotion<T, D>& k,
                                              const T& fn, const T& dt, const W& w,
                                              History<T, D>& h, ContactForce<T, D>& out) {
    using A = TangentAlgebra<D>;
    const Mask<T> on = c.kind != T(0.0) && c.mu_r > T(0.0);
    if (!any(on)) return;
    // The dashpots' rate, and the spring's (the half-step one in the second-order scheme).
    const Tan<T, D> rate = rolling_rate<T, D>(k.w_rel, k.n);
    const Tan<T, D> spring_rate = rolling_rate<T, D>(k.w_spring, k.n);
    const T limit = c.mu_r * k.r_eff * max(fn, T(0.0));
    if (all(c.kind == T(1.0))) {
      const T speed = sqrt(A::template norm2<T>(rate));
      const Mask<T> rolls = on && speed > T(0.0);
      if (maybe(rolls)) {
        const Tan<T, D> m = Tan<T, D>(rate * (-w.cell(limit) / speed));
        out.couple = select(rolls, Tan<T, D>(out.couple + m), out.couple);
        out.dash_couple = select(rolls, Tan<T, D>(out.dash_couple + m), out.dash_couple);
        out.rolling_lost = select(rolls, T(out.rolling_lost - A::template inner<T>(m, rate) * dt),
                                  out.rolling_lost);
      }
      return;
    }
    // kr is 0 where mu_r is: the spring is then gone, and holds and gives nothing.
    const T kr = spring_stiffness(c, out.kn, k.r_eff);
    const auto s = SpringSlider<D>::advance(h.spring, k.n, kr,
                                            Tan<T, D>(spring_rate * (-w.step(kr * dt))), limit);
    Tan<T, D> m = h.spring.s;
    const Mask<T> sticks = on && !s.slip && kr > T(0.0);
    if (maybe(sticks)) {
      // The dashpot adds at most what the plastic limit leaves: the contact never carries
      // more than mu_r R* |F_n| (at the onset of rolling C_r omega_r alone can be many
      // times the limit).
      const Tan<T, D> dash = A::template within<T>(
          m, Tan<T, D>(rate * (-w.cell(c.eta_r * T(2.0) * sqrt(k.i_roll * kr)))), limit);
      m = select(sticks, Tan<T, D>(m + dash), m);
      out.dash_couple = select(sticks, Tan<T, D>(out.dash_couple + dash), out.dash_couple);
      out.rolling_lost = select(sticks, T(out.rolling_lost - A::template inner<T>(dash, rate) * dt),
                                out.rolling_lost);
    }
    out.couple = select(on, Tan<T, D>(out.couple + m), out.couple);
    out.stored_couple = select(on, T(out.stored_couple + s.stored), out.stored_couple);
    out.couple_slipped = select(on, T(out.couple_slipped + s.lost), out.couple_slipped);
    out.rolling_lost = select(on, T(out.rolling_lost + s.lost), out.rolling_lost);
  }
  template <class T, int D>
  static Mask<T> holds(const History<T, D>& h) {
    return SpringSlider<D>::holds(h.spring);
  }
  template <class T, int D>
  static T released(const History<T, D>& h) {
    return SpringSlider<D>::released(h.spring);
  }
  // Its dashpot, or type A's couple (booked as one: the kicks book its work).
  template <class P>
  static bool damps(const P& m, const LawOptions& o) {
    if (o.rolling == LawOptions::Rolling::Off || !(m.mu_r > 0)) return false;
    return o.rolling == LawOptions::Rolling::Constant || m.eta_r > 0;
  }
  // The rolling mode (PairStiffness::rotation): k_r at the normal stiffness of the scale,
  // and its dashpot.
  static void stiffness(const Coef<double>& c, const PairScale& p, PairStiffness& s) {
    if (c.kind != 2 || !(c.mu_r > 0)) return;
    const double kr = spring_stiffness(c, s.normal.k, p.r_eff);
    s.rotation = {kr, c.eta_r * 2 * std::sqrt(p.i_roll * kr)};
  }
};

}  // namespace edem::law
