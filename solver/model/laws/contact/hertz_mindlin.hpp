// Hertz-Mindlin: the normal slot `hertz`, its dashpot `tsuji` and the tangential slot
// `mindlin`, for elastic spheres of Young's modulus E and Poisson's ratio nu (Johnson,
// Contact Mechanics, 1985, Sec. 4.2 and 7.2). A pair of materials a, b in contact has
//   E* = 1 / ((1 - nu_a^2) / E_a + (1 - nu_b^2) / E_b),
//   G* = 1 / ((2 - nu_a) / G_a + (2 - nu_b) / G_b),  G = E / (2 (1 + nu)),
// and, at overlap delta with R* = r_i r_j / (r_i + r_j) and contact radius a = sqrt(R* delta):
//   normal force (4/3) E* sqrt(R*) delta^(3/2), tangent stiffness 2 E* a;
//   Mindlin's (no-slip) tangential stiffness 8 G* a, the spring limited by mu F_n.
// 2-D scenes take the same law for their disks (a sphere's law on a disk's contact, as
// 2-D granular codes commonly do; a cylinder's line contact would differ).
// The dashpot is Tsuji, Tanaka & Ishida's (1992): alpha sqrt(m* K) delta^(1/4) times the
// normal relative velocity, K = (4/3) E* sqrt(R*). With it the restitution depends on
// alpha alone (the impact velocity scales out), and alpha is found at set-up from the
// restitution e asked for (tsuji_alpha). The contact ends when the overlap does, as the
// linear law's (the force may pull briefly), so e is exactly that of the dashpot's ODE.
#pragma once

#include <array>
#include <cmath>

#include "core/lanes.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/spring_slider.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

// alpha for a restitution e in (0, 1] (1: no dashpot), in closed form. Tsuji et al.
// (1992) gave alpha(e) as a graph; the dimensionless impact x'' = -x^(3/2) - alpha x^(1/4) x'
// (delta and t scaled so that m*, K and the impact velocity are 1) maps exactly, by
// delta ~ x^(4/5), onto a linear spring-dashpot of damping ratio zeta = alpha / sqrt(5),
// whose restitution is exp(-pi zeta / sqrt(1 - zeta^2)) (Antypov & Elliott 2011, EPL 94,
// 50004; Feng 2026, arXiv:2603.27764, for any power law). So alpha = sqrt(5) (-ln e) /
// sqrt(pi^2 + ln^2 e): exact, where the RK4 bisection it replaces was 1e-5 off (tested
// against an independent integration of the ODE).
inline double tsuji_alpha(double e) {
  if (e >= 1) return 0;
  const double l = std::log(e);
  return std::sqrt(5.0) * -l / std::sqrt(3.141592653589793 * 3.141592653589793 + l * l);
}

struct HertzNormal {
  static constexpr bool kinematics = true;  // reads R*
  struct Params {
    double youngs_modulus = 0, poisson_ratio = -2;  // -2: not given (E without nu is an error)
  };
  using Key = ParameterKey<Params>;
  static constexpr std::array<Key, 2> keys{{
      {.name = "E",
       .kind = Key::Kind::Number,
       .number = &Params::youngs_modulus,
       .required = true,
       .above_min = true,
       .unit = "Pa",
       .doc = "Young's modulus (Hertz-Mindlin)",
       .rank = 1,
       .law = kLawHertz},
      {.name = "nu",
       .kind = Key::Kind::Number,
       .number = &Params::poisson_ratio,
       .required = true,
       .min = -1,
       .above_min = true,
       .why = "Poisson's ratio lies in (-1, 0.5]",
       .doc = "Poisson's ratio (Hertz-Mindlin), at most 0.5",
       .rank = 1,
       .law = kLawHertz},
  }};
  template <class T>
  struct Coef {
    T e_star, g_star;  // Pa
  };
  template <class P>
  static Coef<double> between(const P& a, const P& b) {
    const double ea = a.youngs_modulus, eb = b.youngs_modulus;
    const double na = a.poisson_ratio, nb = b.poisson_ratio;
    const double ga = ea / (2 * (1 + na)), gb = eb / (2 * (1 + nb));
    return {1 / ((1 - na * na) / ea + (1 - nb * nb) / eb), 1 / ((2 - na) / ga + (2 - nb) / gb)};
  }
  // K = (4/3) E* sqrt(R*): the force is K delta^(3/2), the energy (2/5) K delta^(5/2).
  template <class T>
  static T k_hertz(const Coef<T>& c, const T& r_eff) {
    return T(4.0 / 3.0) * c.e_star * sqrt(r_eff);
  }
  template <class T, class K>
  [[gnu::always_inline]] static T force(const Coef<T>& c, const K& k) {
    const T d = max(k.overlap, T(0.0));
    return k_hertz(c, k.r_eff) * d * sqrt(d);
  }
  template <class T, class K>
  static T energy(const Coef<T>& c, const K& k) {
    const T d = max(k.overlap, T(0.0));
    return T(0.4) * k_hertz(c, k.r_eff) * d * d * sqrt(d);
  }
  // The tangent stiffness 2 E* a at contact radius a.
  template <class T>
  static T tangent_stiffness(const Coef<T>& c, const T& a) {
    return T(2.0) * c.e_star * a;
  }
  template <class T, class K, class F>
  static void tangent(const Coef<T>& c, const K& k, F& out) {
    out.a = sqrt(k.r_eff * max(k.overlap, T(0.0)));
    out.kn = tangent_stiffness(c, out.a);
  }
  // At the largest overlap expected.
  static void stiffness(const Coef<double>& c, const PairScale& p, PairStiffness& s) {
    s.normal.k = tangent_stiffness(c, std::sqrt(p.r_eff * p.overlap));
  }
};

struct TsujiDamping {
  static constexpr bool kinematics = true;  // reads m*
  struct Params {
    double restitution = 1;
  };
  using Key = ParameterKey<Params>;
  static constexpr std::array<Key, 1> keys{{
      {.name = "restitution",
       .kind = Key::Kind::Number,
       .number = &Params::restitution,
       .above_min = true,
       .why = "a restitution lies in (0, 1]",
       .doc = "normal restitution of a head-on impact, sets Tsuji's dashpot (1: none; Hertz)",
       .rank = 2,
       .law = kLawHertz},
  }};
  template <class T>
  struct Coef {
    T alpha;  // Tsuji's coefficient, from the pair's mean restitution
  };
  template <class P>
  static Coef<double> between(const P& a, const P& b) {
    return {tsuji_alpha(0.5 * (a.restitution + b.restitution))};
  }
  template <class T, class N, class K, class W>
  [[gnu::always_inline]] static T force(const Coef<T>& c, const N& cn, const K& k, const W& w) {
    // No dashpot where alpha is 0 (a restitution of 1): the pair's, so masked on lanes.
    const Mask<T> damped = c.alpha > T(0.0);
    if (!maybe(damped)) return T(0.0);
    const T d = max(k.overlap, T(0.0));
    const T eta = c.alpha * sqrt(k.m_eff * HertzNormal::k_hertz(cn, k.r_eff)) * sqrt(sqrt(d));
    return select(damped, T(w.cell(eta) * k.vn), T(0.0));
  }
  // The dashpot's coefficient at the largest overlap expected, for an element pair of the
  // lightest mass (the critical step passes it as m*; see critical_step.cpp).
  template <class N>
  static void stiffness(const Coef<double>& c, const N& cn, const PairScale& p, PairStiffness& s) {
    s.normal.c = c.alpha * std::sqrt(p.m_eff * HertzNormal::k_hertz(cn, p.r_eff)) *
                 std::sqrt(std::sqrt(p.overlap));
  }
  template <class P, class O>
  static bool damps(const P& m, const O&) {
    return m.restitution < 1;
  }
};

// Mindlin's tangential spring 8 G* a, with a Coulomb slider; no tangential dashpot.
struct MindlinFriction {
  struct Params {};
  static constexpr std::array<ParameterKey<Params>, 0> keys{};
  template <class T>
  struct Coef {
    T g_star, mu;
  };
  template <class T, int D>
  struct History {
    SpringHistory<Tan<T, D>, T> spring;
    static History zero() { return {{TangentAlgebra<D>::template zero<T>(), T(0.0)}}; }
  };
  template <class P>
  static Coef<double> between(const P& a, const P& b) {
    return {HertzNormal::between(a, b).g_star, 0.5 * (a.mu + b.mu)};
  }
  // Mindlin's stiffness 8 G* a at contact radius a.
  template <class T>
  static T spring_stiffness(const Coef<T>& c, const T& a) {
    return T(8.0) * c.g_star * a;
  }
  template <class T, int D, class W>
  [[gnu::always_inline]] static void evaluate(const Coef<T>& c, const ContactMotion<T, D>& k,
                                              const T& fn, const T& dt, const W& w,
                                              History<T, D>& h, ContactForce<T, D>& out) {
    const T a = sqrt(k.r_eff * max(k.overlap, T(0.0)));
    const T kt = spring_stiffness(c, a);
    const auto s = SpringSlider<D>::advance(
        h.spring, k.n, kt, Tan<T, D>(w.step(kt * dt) * k.vt_spring), T(c.mu * max(fn, T(0.0))));
    out.slip = s.slip;
    out.slipped = s.lost;
    out.dash_t = TangentAlgebra<D>::template zero<T>();
    out.ft = h.spring.s;
    out.stored_tangential = s.stored;
  }
  template <class T, int D>
  static void tangent(const Coef<T>& c, ContactForce<T, D>& out) {
    out.kt = spring_stiffness(c, out.a), out.eta_t = T(0.0);
  }
  template <class T, int D>
  static Mask<T> holds(const History<T, D>& h) {
    return SpringSlider<D>::holds(h.spring);
  }
  template <class T, int D>
  static T released(const Coef<T>&, const History<T, D>& h) {
    return SpringSlider<D>::released(h.spring);
  }
  template <class N>
  static void stiffness(const Coef<double>& c, const N&, const PairScale& p, PairStiffness& s) {
    s.shear = {spring_stiffness(c, std::sqrt(p.r_eff * p.overlap)), 0};
  }
  template <class P, class O>
  static bool damps(const P&, const O&) {
    return false;  // no tangential dashpot (nor, so, a twisting one)
  }
};

}  // namespace edem::law
