// A contact law composed of slots (paper Sec. 2, the element-spring): normal, damping,
// tangential, rolling and twisting, called in turn, as LAMMPS's GranularModel calls its
// sub-models. Each slot is one file under model/laws/contact/ and declares, once:
// - `Coef<T>`: its coefficients for a pair of materials (`between(a, b)`: the mean of
//   each, equal sets giving that set's values exactly), all of number type T;
// - `History<T, D>`: what it carries from step to step per contact (empty if nothing);
// - `evaluate`: its share of the force, a template over T (double, or lanes in the vector
//   loops: core/lanes.hpp), with the ledger terms it books;
// - `stiffness`: its modes for the critical step (model/stiffness.hpp), at a pair's
//   scale (its R* and the largest overlap expected: PairScale).
// A slot that is off (NoRolling, NoTwisting) has empty coefficients and history and
// evaluates to nothing: its loops compile without it and cost nothing. A slot that puts a
// couple on the pair (rolling, twisting) says so (`couples`); the loops then fill the
// motion's spins and inertias and apply the couple.
//
// The velocities the dashpots and the spring's increment see, and their weights, come
// from the dashpot scheme (Scene::DashpotScheme): `Whole` for the half-step scheme,
// `Fractions` for the second-order one (element_spring.hpp, contact_fractions).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/geometry.hpp"
#include "core/lanes.hpp"
#include "model/laws/contact/tangent_algebra.hpp"
#include "model/parameters.hpp"
#include "model/stiffness.hpp"

namespace edem::law {

// The half-step scheme: every dashpot and the spring's increment count whole.
struct Whole {
  template <class T>
  T cell(const T& x) const {
    return x;
  }
  template <class T>
  T step(const T& x) const {
    return x;
  }
};
// The second-order scheme: a dashpot coefficient weighted by the fraction of the step's
// time cell the pair is in contact (`cell_`), the spring's increment by the fraction of
// the step (`step_`).
template <class T>
struct Fractions {
  T cell_, step_;
  T cell(const T& x) const { return cell_ * x; }
  T step(const T& x) const { return x * step_; }
};

// A contact's relative motion, in the pair's frame (pair_frame.hpp). The last five are
// filled only for a model that reads them (ContactModel::kinematics): R* and m* for
// Hertz-Mindlin and the rolling spring, the spins and the rolling inertia for the couples.
template <class T, int D>
struct ContactMotion {
  T overlap;             // r_i + r_j - d: > 0 in contact
  T vn;                  // normal relative velocity the dashpots see, > 0 separating
  Tan<T, D> vt;          // tangential relative velocity at the common point the dashpots see
  Tan<T, D> vt_spring;   // ... and the tangential spring's increment (the half-step one)
  V<T, D> n;             // unit normal from i to j (3-D: the history is kept in its tangent plane)
  Tan<T, D> w_rel{};     // omega_i - omega_j the dashpots see (2-D about z)
  Tan<T, D> w_spring{};  // ... and the rolling and twisting springs' increment (half-step)
  T r_eff{};             // R* = r_i r_j / (r_i + r_j) (a planar wall: r_i)
  T m_eff{};             // m* = m_i m_j / (m_i + m_j) (a wall element or planar wall: m_i)
  T i_roll{};  // rolling inertia 1 / (1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)) (Ai 2011)
};

// What a contact law gives back: the force on i as a normal part (compression positive)
// and a tangential one, the dashpots' shares of them (booked in the kicks), and the
// ledger terms in the order the loops book them. A model with couples also gives the
// couple on i (on j its opposite, so angular momentum is kept) and its ledger terms.
template <class T, int D>
struct ContactForce {
  T fn;                 // normal: on i, -fn n (springs and dashpot)
  Tan<T, D> ft;         // tangential force on i (spring and dashpot, or the slider)
  T dash_n;             // the normal dashpot's share: on i, dash_n n
  Tan<T, D> dash_t;     // the tangential dashpot while sticking (none while sliding: `slip`)
  Mask<T> slip;         // the slider holds the tangential spring at the Coulomb limit
  T stored_normal;      // J: the normal spring's energy now
  T slipped;            // J: dissipated by the slider this step (0 while sticking)
  T stored_tangential;  // J: the tangential spring's energy now
  // Set by the normal and tangential slots for the couples' slots: the normal spring's
  // tangent stiffness, the tangential spring's stiffness and dashpot, and the contact
  // radius a = sqrt(R* overlap).
  T kn, kt, eta_t, a;
  // Couples (rolling and twisting): on i (2-D about z), their dashpots' share, the
  // energy their springs hold now and what their sliders (and softening springs) gave up
  // this step.
  Tan<T, D> couple, dash_couple;
  T stored_couple, couple_slipped;
  // J: each couple's loss this step, for the ledger's account of it: its slider's share of
  // couple_slipped and its dashpot's work -M_d . omega_rel dt (the couple M_d on i, -M_d
  // on j, at the dashpots' spins). Part of the ledger's dissipated, not added to it: the
  // kicks book the dashpot's work exactly (element_step.hpp), this is its share to O(dt^2).
  T rolling_lost, twisting_lost;
};

// The scale of a pair for its stiffness at set-up (the critical step): R*, and the
// largest overlap expected (a nonlinear spring's stiffness grows with it).
struct PairScale {
  double r_eff = 0, overlap = 0, m_eff = 0, i_roll = 0;
};

// The law's options a scene chooses (contact_law), for the slots that have several forms.
// `no_tension` (contact_law.normal_damping): the normal dashpot pulls no harder than the
// spring pushes, so that F_n >= 0 (LAMMPS's limit_damping, PFC's dashpot mode 1); by
// default (`full`) the Voigt element acts for as long as the elements overlap and its
// dashpot may pull near the contact's end (the linear oscillator's exact restitution).
struct LawOptions {
  enum class Rolling { Off, Constant, ElasticPlastic };
  Rolling rolling = Rolling::Off;
  bool twisting = false;
  enum class Adhesion { Off, Dmt, Sjkr };
  Adhesion adhesion = Adhesion::Off;
  bool no_tension = false;
};

// Plain data of one number type: a slot's coefficients or history, all fields T.
template <class S, class T>
inline constexpr std::size_t fields_of = sizeof(S) / sizeof(T);

struct NoAdhesion;
template <class Normal, class Damping, class Tangential, class Rolling, class Twisting,
          class Adhesion = NoAdhesion>
struct ContactModel {
  using Slots = std::tuple<Normal, Damping, Tangential, Rolling, Twisting, Adhesion>;
  // Whether the pair carries couples (the loops apply them), and whether the slots read
  // the motion's R*, m*, spins and rolling inertia (the loops fill them).
  static constexpr bool couples = Rolling::couples || Twisting::couples;
  static constexpr bool adheres = !std::is_same_v<Adhesion, NoAdhesion>;
  static constexpr bool kinematics =
      couples || Normal::kinematics || Damping::kinematics || adheres;

  template <class T>
  struct Coef {
    [[no_unique_address]] typename Normal::template Coef<T> normal;
    [[no_unique_address]] typename Damping::template Coef<T> damping;
    [[no_unique_address]] typename Tangential::template Coef<T> tangential;
    [[no_unique_address]] typename Rolling::template Coef<T> rolling;
    [[no_unique_address]] typename Twisting::template Coef<T> twisting;
    [[no_unique_address]] typename Adhesion::template Coef<T> adhesion;
    T pull;  // 1: the normal dashpot may pull (full), 0: no tension (LawOptions)
  };
  template <class T, int D>
  struct History {
    [[no_unique_address]] typename Tangential::template History<T, D> tangential;
    [[no_unique_address]] typename Rolling::template History<T, D> rolling;
    [[no_unique_address]] typename Twisting::template History<T, D> twisting;
    static History zero() {
      return {Tangential::template History<T, D>::zero(), Rolling::template History<T, D>::zero(),
              Twisting::template History<T, D>::zero()};
    }
  };

  // Two parameter sets in contact (an element of material a on one of b): any struct
  // holding each slot's parameters (a model's Params, or a Material).
  template <class P>
  static Coef<double> between(const P& a, const P& b, const LawOptions& o = {}) {
    return {Normal::between(a, b),     Damping::between(a, b),     Tangential::between(a, b),
            Rolling::between(a, b, o), Twisting::between(a, b, o), Adhesion::between(a, b, o),
            o.no_tension ? 0.0 : 1.0};
  }

  // The law at one contact (or W at once): the normal spring and its dashpot, then the
  // tangential spring limited by the slider (it needs the normal force), then rolling and
  // twisting. Every slot with a slider keeps its limit with its dashpot included
  // (TangentAlgebra::within): the tangential force never exceeds mu max(F_n, 0), nor a
  // couple its own limit, and a pair with F_n <= 0 carries none. `h` is updated in place; `dt` is
  // the step.
  template <class T, int D, class W>
  [[gnu::always_inline]] static ContactForce<T, D> evaluate(const Coef<T>& c,
                                                            const ContactMotion<T, D>& k,
                                                            const T& dt, const W& w,
                                                            History<T, D>& h) {
    ContactForce<T, D> out;
    if constexpr (couples) {
      out.couple = out.dash_couple = TangentAlgebra<D>::template zero<T>();
      out.stored_couple = out.couple_slipped = T(0.0);
      out.rolling_lost = out.twisting_lost = T(0.0);
    }
    const T spring = Normal::force(c.normal, k);
    out.dash_n = Damping::force(c.damping, c.normal, k, w);
    // No tension: the dashpot's pull is clipped at the spring's push (F_n >= 0).
    out.dash_n = select(c.pull == T(0.0), min(out.dash_n, spring), out.dash_n);
    out.fn = spring - out.dash_n;
    out.stored_normal = Normal::energy(c.normal, k);
    if constexpr (adheres) {  // the pull, and its potential with the spring's energy
      out.fn = out.fn - Adhesion::force(c.adhesion, k);
      out.stored_normal = out.stored_normal + Adhesion::energy(c.adhesion, k);
    }
    if constexpr (couples) Normal::tangent(c.normal, k, out);
    Tangential::evaluate(c.tangential, k, out.fn, dt, w, h.tangential, out);
    if constexpr (couples) Tangential::tangent(c.tangential, out);
    Rolling::evaluate(c.rolling, k, out.fn, dt, w, h.rolling, out);
    Twisting::evaluate(c.twisting, k, out.fn, dt, w, h.twisting, out);
    return out;
  }

  // A contact lost: what its springs held is released (dissipated) and their histories
  // cleared. Whether anything is held (`holds`), and how much.
  template <class T, int D>
  static Mask<T> holds(const History<T, D>& h) {
    if constexpr (couples)
      return Tangential::holds(h.tangential) || Rolling::template holds<T, D>(h.rolling) ||
             Twisting::template holds<T, D>(h.twisting);
    else
      return Tangential::holds(h.tangential);
  }
  // The rolling and the twisting springs' part (the ledger's account of the couples).
  template <class T, int D>
  static std::array<T, 2> released_couples(const History<T, D>& h) {
    if constexpr (couples)
      return {Rolling::template released<T, D>(h.rolling),
              Twisting::template released<T, D>(h.twisting)};
    else
      return {T(0.0), T(0.0)};
  }
  template <class T, int D>
  static T released(const Coef<T>& c, const History<T, D>& h) {
    if constexpr (couples) {
      const auto [rolling, twisting] = released_couples<T, D>(h);
      return Tangential::released(c.tangential, h.tangential) + rolling + twisting;
    } else {
      return Tangential::released(c.tangential, h.tangential);
    }
  }

  // Whether a material's contacts have a dashpot (or a couple booked as one), whose work
  // the kicks then book: any slot's, as each declares (damps).
  template <class P>
  static bool damped(const P& m, const LawOptions& o) {
    return Damping::damps(m, o) || Tangential::damps(m, o) || Rolling::damps(m, o) ||
           Twisting::damps(m, o) || Adhesion::damps(m, o);
  }

  // The normal spring's tangent stiffness at an overlap (a servo wall's gain, walls.hpp).
  static double normal_stiffness(const Coef<double>& c, double r_eff, double overlap) {
    PairStiffness s;
    Normal::stiffness(c.normal, PairScale{r_eff, overlap, 0, 0}, s);
    return s.normal.k;
  }

  // The modes the critical step sees (model/critical_step.cpp), at the pair's scale.
  static PairStiffness stiffness(const Coef<double>& c, const PairScale& p) {
    PairStiffness s;
    Normal::stiffness(c.normal, p, s);
    Damping::stiffness(c.damping, c.normal, p, s);
    Tangential::stiffness(c.tangential, c.normal, p, s);
    Rolling::stiffness(c.rolling, p, s);
    Twisting::stiffness(c.twisting, c.tangential, p, s);
    return s;
  }
};

// W pairs' coefficients (or histories) as lanes, from a function giving field k of every
// lane: S<double> and S<L> hold their fields, all of their number type, in one order.
template <class L, class S, class Field, std::size_t... K>
[[gnu::always_inline]] inline S gather_fields(Field&& field, std::index_sequence<K...>) {
  return std::bit_cast<S>(std::array<L, sizeof...(K)>{field(K)...});
}
template <class L, class S, class Field>
[[gnu::always_inline]] inline S gather_fields(Field&& field) {
  constexpr std::size_t n = sizeof(S) / sizeof(L);
  static_assert(std::is_trivially_copyable_v<S> && sizeof(S) == n * sizeof(L));
  return gather_fields<L, S>(field, std::make_index_sequence<n>{});
}

}  // namespace edem::law
