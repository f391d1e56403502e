// The element-spring at a contact (paper Sec. 2): a linear normal spring and dashpot
// acting while the elements overlap, and an incremental tangential spring and dashpot
// limited by a Coulomb slider (Cundall-Strack). The lines below compose it from its slots
// (contact_model.hpp): the paper's model (`ElementSpring`, no rolling or twisting
// resistance: what every scene runs unless its contact_law asks for more), and those a
// scene's contact_law can ask for, which add the rolling and twisting slots:
// `RollingSpring` (linear), `HertzSpring` (Hertz-Mindlin) and `AdhesiveHertzSpring`. Every
// model runs on the lane of one and on 4 and 8 lanes. Everything that evaluates an
// element-spring (the pair loops, the planar walls, the outputs, the critical step) runs
// the scene's model, chosen once by with_contact_model.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "core/geometry.hpp"
#include "model/energy.hpp"
#include "model/laws/contact/adhesion.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/coulomb_friction.hpp"
#include "model/laws/contact/hertz_mindlin.hpp"
#include "model/laws/contact/linear_normal.hpp"
#include "model/laws/contact/off.hpp"
#include "model/laws/contact/pair_frame.hpp"
#include "model/laws/contact/rolling_resistance.hpp"
#include "model/laws/contact/twisting_resistance.hpp"
#include "model/laws/contact/viscous_damping.hpp"

namespace edem {

using ElementSpring = law::ContactModel<law::LinearNormal, law::ViscousDamping,
                                        law::CoulombFriction, law::NoRolling, law::NoTwisting>;
using RollingSpring =
    law::ContactModel<law::LinearNormal, law::ViscousDamping, law::CoulombFriction,
                      law::RollingResistance, law::TwistingResistance>;
using HertzSpring = law::ContactModel<law::HertzNormal, law::TsujiDamping, law::MindlinFriction,
                                      law::RollingResistance, law::TwistingResistance>;
// Hertz-Mindlin with adhesion (contact_law.adhesion: dmt or sjkr).
using AdhesiveHertzSpring =
    law::ContactModel<law::HertzNormal, law::TsujiDamping, law::MindlinFriction,
                      law::RollingResistance, law::TwistingResistance, law::Adhesion>;
// X(model) for each model above: where every model is instantiated (the pair loops, the
// vector units), the list is this one.
#define EDEM_FOR_EACH_CONTACT_MODEL(X) \
  X(ElementSpring) X(RollingSpring) X(HertzSpring) X(AdhesiveHertzSpring)
// The same list as types (what holds one model of them: Contacts' variant).
template <class... M>
struct ContactModels {};
namespace detail {
template <class Void, class... M>
struct ModelsAfter {
  using type = ContactModels<M...>;
};
}  // namespace detail
#define EDEM_MODEL_TYPE(M) , M
using AllContactModels =
    detail::ModelsAfter<void EDEM_FOR_EACH_CONTACT_MODEL(EDEM_MODEL_TYPE)>::type;
#undef EDEM_MODEL_TYPE
// A pair of materials' coefficients, and a contact's history (the paper's model).
using ContactCoef = ElementSpring::Coef<double>;
template <int D>
using ContactHistory = ElementSpring::History<double, D>;

// Every contact slot a model holds, each once: a material carries all their parameters,
// and their keys are the material's (each key says which contact-law options take it:
// parameters.hpp).
template <class... S>
struct SlotSet {
  struct Params : S::Params... {};
  static constexpr auto keys = parameter_table<Params>(S::keys...);
  template <class T>
  static constexpr bool holds = (std::is_same_v<T, S> || ...);
};
using ContactSlots = SlotSet<law::LinearNormal, law::ViscousDamping, law::CoulombFriction,
                             law::HertzNormal, law::TsujiDamping, law::MindlinFriction,
                             law::RollingResistance, law::TwistingResistance, law::Adhesion>;
using ContactParams = ContactSlots::Params;
inline constexpr auto kContactKeys = ContactSlots::keys;
// Every model's slots are in the set (or off).
template <class M>
inline constexpr bool kSlotsDeclared = []<class... S>(std::tuple<S...>*) {
  return ((ContactSlots::holds<S> || std::is_base_of_v<law::SlotOff<S>, S>)&&...);
}(static_cast<typename M::Slots*>(nullptr));
static_assert(kSlotsDeclared<ElementSpring> && kSlotsDeclared<RollingSpring> &&
              kSlotsDeclared<HertzSpring> && kSlotsDeclared<AdhesiveHertzSpring>);

// A scene's contact law (its `contact_law` section): the normal-tangential pair (the
// paper's linear springs, or Hertz-Mindlin), the rolling and twisting slots, and the
// largest overlap expected (x the smaller radius), at which a nonlinear spring's
// stiffness sets the critical step.
struct ContactLaw {
  enum class Normal { Linear, Hertz };
  Normal normal = Normal::Linear;
  law::LawOptions options;
  double expected_overlap = 0.02;
  // The kLaw* bits of the keys it takes (its choices', kLawChoices).
  int features() const;
  // The paper's model: nothing beyond it asked for.
  bool paper() const { return features() == kLawLinear; }
  // Whether a material's contacts have a dashpot (or a couple booked as one, type A
  // rolling), whose work the kicks then book: the scene's model's slots say (damps).
  template <class P>
  bool damped(const P& m) const;
};

// contact_law's choices, each declared once: its key, its names in the order of its
// values, and where in ContactLaw the value lives. The scene reader, the resolved scene
// and the key list read them from here (the one other key, expected_overlap, is a number).
struct LawChoice {
  const char* key;
  std::array<const char*, 3> names;  // nullptr past the last
  std::array<int, 3> bits;           // each value's kLaw* bit: the keys it takes (0: none)
  int (*get)(const ContactLaw&);
  void (*set)(ContactLaw&, int);
  int count() const {
    int n = 0;
    while (n < static_cast<int>(names.size()) && names[n] != nullptr) ++n;
    return n;
  }
};
inline constexpr std::array<LawChoice, 5> kLawChoices{{
    {"normal",
     {"linear", "hertz", nullptr},
     {kLawLinear, kLawHertz, 0},
     [](const ContactLaw& l) { return static_cast<int>(l.normal); },
     [](ContactLaw& l, int k) { l.normal = static_cast<ContactLaw::Normal>(k); }},
    {"normal_damping",
     {"full", "no_tension", nullptr},
     {0, 0, 0},
     [](const ContactLaw& l) { return l.options.no_tension ? 1 : 0; },
     [](ContactLaw& l, int k) { l.options.no_tension = k == 1; }},
    {"rolling",
     {"off", "constant", "elastic_plastic"},
     {0, kLawRolling, kLawRolling},
     [](const ContactLaw& l) { return static_cast<int>(l.options.rolling); },
     [](ContactLaw& l, int k) { l.options.rolling = static_cast<law::LawOptions::Rolling>(k); }},
    {"twisting",
     {"off", "marshall", nullptr},
     {0, kLawTwisting, 0},
     [](const ContactLaw& l) { return l.options.twisting ? 1 : 0; },
     [](ContactLaw& l, int k) { l.options.twisting = k == 1; }},
    {"adhesion",
     {"off", "dmt", "sjkr"},
     {0, kLawAdhesion, kLawAdhesion},
     [](const ContactLaw& l) { return static_cast<int>(l.options.adhesion); },
     [](ContactLaw& l, int k) { l.options.adhesion = static_cast<law::LawOptions::Adhesion>(k); }},
}};
inline int ContactLaw::features() const {
  int bits = 0;
  for (const auto& c : kLawChoices) bits |= c.bits[c.get(*this)];
  return bits;
}
// The name a kLaw* bit goes by (edem keys' column `law`): the value's where a choice's
// every value has one (normal: linear, hertz), else the choice's key (rolling, ...).
inline const char* law_bit_name(int bit) {
  if (bit == 0) return "any";
  for (const auto& c : kLawChoices)
    for (int k = 0; k < c.count(); ++k)
      if (c.bits[k] == bit) return c.bits[0] != 0 ? c.names[k] : c.key;
  return "any";
}

// contact_law's keys: the choices', then expected_overlap.
inline std::vector<const char*> contact_law_keys() {
  std::vector<const char*> keys;
  for (const auto& c : kLawChoices) keys.push_back(c.key);
  keys.push_back("expected_overlap");
  return keys;
}

// f(std::type_identity<Model>{}) with the scene's model.
template <class F>
decltype(auto) with_contact_model(const ContactLaw& law, F&& f) {
  if (law.normal == ContactLaw::Normal::Hertz) {
    if (law.options.adhesion != law::LawOptions::Adhesion::Off)
      return f(std::type_identity<AdhesiveHertzSpring>{});
    return f(std::type_identity<HertzSpring>{});
  }
  if (!law.paper()) return f(std::type_identity<RollingSpring>{});
  return f(std::type_identity<ElementSpring>{});
}

template <class P>
bool ContactLaw::damped(const P& m) const {
  return with_contact_model(*this,
                            [&]<class M>(std::type_identity<M>) { return M::damped(m, options); });
}

// The force on i of a contact's law as a vector: the tangential force less the normal
// one, -fn n (2-D: ft t with t = perp(n)); and the dashpots' share, dash_n n and the
// tangential dashpot while sticking.
template <class T, int D>
[[gnu::always_inline]] inline law::V<T, D> force_on_i(const law::ContactForce<T, D>& f,
                                                      const law::V<T, D>& n) {
  if constexpr (D == 2) {
    const law::V<T, 2> t(-n.y(), n.x());
    return law::V<T, 2>(f.ft * t - f.fn * n);
  } else {
    return law::V<T, 3>((-f.fn) * n + f.ft);
  }
}
template <class T, int D>
[[gnu::always_inline]] inline law::V<T, D> dashpot_on_i(const law::ContactForce<T, D>& f,
                                                        const law::V<T, D>& n) {
  using law::select;
  if constexpr (D == 2) {
    const law::V<T, 2> t(-n.y(), n.x());
    const T dash_t = select(f.slip, T(0.0), f.dash_t);
    return law::V<T, 2>(f.dash_n * n + dash_t * t);
  } else {
    const law::V<T, 3> normal = f.dash_n * n;
    return select(f.slip, normal, law::V<T, 3>(normal + f.dash_t));
  }
}

// Where a contact's onset or end falls within a step (the second-order dashpot scheme),
// from the overlap now (`overlap`, negative for a gap) and the normal relative velocity
// (> 0 separating), the overlap taken as linear in time: the fraction of the time cell
// [t - dt/2, t + dt/2] in contact (the dashpots' weight; velocity at the full step), and
// of the step [t - dt, t] (the tangential spring's first increment; half-step velocity).
// A dashpot switches on and off with its contact: sampled whole, that jump is an O(dt)
// impulse error, and so is a first increment counted from before the contact began.
struct ContactFractions {
  double cell = 1, step = 1;
};
// One number or lanes (a select of each branch's value: std::clamp's order).
template <class T>
[[gnu::always_inline]] inline law::Fractions<T> step_fractions(const T& overlap, const T& vn_full,
                                                               const T& vn_half, const T& dt) {
  using law::abs, law::max, law::min, law::select;
  const T rate = abs(vn_full) * dt;  // overlap change over one step
  const T cell = select(overlap < T(0.5) * rate,
                        T(min(max(T(T(0.5) + overlap / rate), T(0.0)), T(1.0))), T(1.0));
  const T before = overlap + vn_half * dt;  // the overlap at t - dt
  const T step = select(before < T(0.0),
                        select(overlap > T(0.0), T(overlap / (overlap - before)), T(0.0)), T(1.0));
  return {cell, step};
}
inline ContactFractions contact_fractions(double overlap, double vn_full, double vn_half,
                                          double dt) {
  const auto f = step_fractions(overlap, vn_full, vn_half, dt);
  return {f.cell_, f.step_};
}

// What the law on PairFrames reads besides them, for a model with kinematics
// (ContactModel::kinematics): the relative spin and the pair's R*, m* and rolling inertia.
template <int D>
struct PairInertia {
  Spin<D> w_rel = zero_spin<D>();
  Spin<D> w_spring = zero_spin<D>();  // the springs' (half-step) relative spin
  double r_eff = 0, m_eff = 0, i_roll = 0;
};
// An element's 1 / (I + m r^2), its inertia about its contact point, from its inverse
// mass and inertia (0 for a body that never moves): one term of the rolling inertia.
template <class T>
[[gnu::always_inline]] inline T inverse_inertia_about_contact(const T& r, const T& inv_m,
                                                              const T& inv_i) {
  using law::select;
  return select(inv_m > T(0.0) && inv_i > T(0.0), T(inv_m * inv_i / (inv_m + r * r * inv_i)),
                T(0.0));
}
// The motion's spins, R*, m* and rolling inertia of elements i and j (j a wall element:
// inverse mass and inertia 0), from their spins, radii, inverse masses and inverse
// inertias; w_rel = omega_i - omega_j. One number or lanes.
template <class T, int D>
[[gnu::always_inline]] inline void fill_pair_kinematics(
    law::ContactMotion<T, D>& k, const law::Tan<T, D>& wi, const law::Tan<T, D>& wj, const T& ri,
    const T& rj, const T& inv_mi, const T& inv_mj, const T& inv_ii, const T& inv_ij) {
  k.w_rel = k.w_spring = law::Tan<T, D>(wi - wj);
  k.r_eff = reduced_radius(ri, rj);
  k.m_eff = T(1.0) / (inv_mi + inv_mj);
  k.i_roll = T(1.0) / (inverse_inertia_about_contact(ri, inv_mi, inv_ii) +
                       inverse_inertia_about_contact(rj, inv_mj, inv_ij));
}
template <int D>
inline PairInertia<D> pair_inertia(const Spin<D>& wi, const Spin<D>& wj, double ri, double rj,
                                   double inv_mi, double inv_mj, double inv_ii, double inv_ij) {
  law::ContactMotion<double, D> k;
  fill_pair_kinematics<double, D>(k, wi, wj, ri, rj, inv_mi, inv_mj, inv_ii, inv_ij);
  return {k.w_rel, k.w_spring, k.r_eff, k.m_eff, k.i_roll};
}
// Of a planar wall (body i of the law: fixed, R* the element's radius) and element j.
template <int D>
inline PairInertia<D> wall_inertia(const Spin<D>& wj, double rj, double inv_mj, double inv_ij) {
  PairInertia<D> p;
  p.w_rel = p.w_spring = -wj;
  p.r_eff = rj;
  p.m_eff = 1 / inv_mj;
  p.i_roll = 1 / inverse_inertia_about_contact(rj, inv_mj, inv_ij);
  return p;
}
template <class T, int D>
inline void fill_inertia(law::ContactMotion<T, D>& k, const PairInertia<D>& p) {
  k.w_rel = p.w_rel, k.w_spring = p.w_spring;
  k.r_eff = p.r_eff, k.m_eff = p.m_eff, k.i_roll = p.i_roll;
}

// A contact's ledger terms, in the order every loop books them: stored (normal), slipped,
// stored (tangential), then the couples' (models with couples), and their account of
// their loss in `couples`. Without `Energy` the stored energy is left out (the compiler
// drops its sum); dissipation is always booked. The paper's model books its slip only
// while slipping (its bits); the others book what their softening springs gave up too
// (spring_slider.hpp).
template <bool Energy, class M, int D>
[[gnu::always_inline]] inline void book(const law::ContactForce<double, D>& f, double& elastic,
                                        double& dissipated, CoupleLoss& couples) {
  if constexpr (Energy) elastic += f.stored_normal;
  if constexpr (M::kinematics)
    dissipated += f.slipped;
  else if (f.slip)
    dissipated += f.slipped;
  if constexpr (Energy) elastic += f.stored_tangential;
  if constexpr (M::couples) {
    if constexpr (Energy) elastic += f.stored_couple;
    dissipated += f.couple_slipped;
    couples.rolling += f.rolling_lost, couples.twisting += f.twisting_lost;
  }
}
// A contact lost: if its springs hold anything (M::holds), it is dissipated, and the
// couples' share of it accounted for; the history cleared.
template <class M, int D>
inline void release_if_held(const typename M::template Coef<double>& law,
                            typename M::template History<double, D>& h, double& dissipated,
                            CoupleLoss& couples) {
  if (!M::holds(h)) return;
  dissipated += M::released(law, h);
  if constexpr (M::couples) {
    const auto [rolling, twisting] = M::template released_couples<double, D>(h);
    couples.rolling += rolling, couples.twisting += twisting;
  }
  h = M::template History<double, D>::zero();
}

// The law on PairFrames, as vectors (planar walls, outputs and tests): the tangential
// spring grows with `f`'s (half-step) velocity, the dashpots act on `dash`'s, with the
// contact fractions `c` (2-D; 3-D runs the half-step scheme, f's velocities whole).
// Returns the force on i and sets `dashpot` to the dashpots' share, `couple` and
// `dash_couple` to the couple on i and its dashpots' share (models with couples; on j
// their opposites); adds the stored energy and the dissipation to `tally`; `h` is the
// contact's history, `p` the pair's spins and inertias (models with kinematics).
template <class M, int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(
    const typename M::template Coef<double>& law, double overlap, const PairFrame<D>& f,
    const PairFrame<D>& dash, ContactFractions c, double dt,
    typename M::template History<double, D>& h, const PairInertia<D>& p, SpringTally& tally,
    Vec<D>& dashpot, Spin<D>& couple, Spin<D>& dash_couple) {
  law::ContactMotion<double, D> k;
  law::ContactForce<double, D> out;
  k.n = f.n;
  if constexpr (M::kinematics) fill_inertia(k, p);
  if constexpr (D == 2) {
    const Vec<D> t(-f.n.y(), f.n.x());
    k.overlap = std::max(overlap, 0.0), k.vn = dash.vn;
    k.vt = dash.vt.dot(t), k.vt_spring = f.vt.dot(t);
    out = M::evaluate(law, k, dt, law::Fractions<double>{c.cell, c.step}, h);
  } else {
    k.overlap = overlap, k.vn = f.vn, k.vt = f.vt, k.vt_spring = f.vt;
    out = M::evaluate(law, k, dt, law::Whole{}, h);
  }
  book<true, M, D>(out, tally.elastic_element, tally.dissipated, tally.couples);
  dashpot = dashpot_on_i<double, D>(out, f.n);
  if constexpr (M::couples) couple = out.couple, dash_couple = out.dash_couple;
  return force_on_i<double, D>(out, f.n);
}
// The half-step scheme: one frame for both, whole steps.
template <class M, int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(
    const typename M::template Coef<double>& law, double overlap, const PairFrame<D>& f, double dt,
    typename M::template History<double, D>& h, const PairInertia<D>& p, SpringTally& tally,
    Vec<D>& dashpot, Spin<D>& couple, Spin<D>& dash_couple) {
  return element_spring_force<M, D>(law, overlap, f, f, ContactFractions{}, dt, h, p, tally,
                                    dashpot, couple, dash_couple);
}

// The paper's model, without couples (tests).
template <int D>
inline Vec<D> element_spring_force(const ContactCoef& law, double overlap, const PairFrame<D>& f,
                                   double dt, ContactHistory<D>& h, double& elastic,
                                   double& dissipated, Vec<D>& dashpot) {
  Spin<D> couple, dash_couple;
  SpringTally tally;
  const Vec<D> on_i = element_spring_force<ElementSpring, D>(
      law, overlap, f, dt, h, PairInertia<D>{}, tally, dashpot, couple, dash_couple);
  elastic += tally.elastic_element, dissipated += tally.dissipated;
  return on_i;
}

}  // namespace edem
