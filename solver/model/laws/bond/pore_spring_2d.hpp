// The pore-spring between disks (2-D). Every part is elastic in total form, not
// incremental: with dphi the (unwrapped) turn of the line of centres and dtheta the
// elements' turns since the spring was made,
//   normal stretch  s     = d - d0,
//   tangential      u     = li0 (dphi - dtheta_i) + lj0 (dphi - dtheta_j)  (the common
//                           point's displacement),
//   rotational      delta = dtheta_j - dtheta_i,
// and U = k_pn s^2 / 2 + k_ps u^2 / 2 + k_pr delta^2 / 2. Forces and moments are its
// derivatives: k_pn s along n; k_ps u d0 / d along the tangent with moments k_ps u li0 and
// k_ps u lj0; the moment k_pr delta on i and -k_pr delta on j. A rigid turn of the pair
// leaves s, u and delta unchanged, so it loads nothing, momentum and angular momentum are
// exact and, undamped, the energy has no drift (an incremental spring, rotated into the
// tangent plane each step, drifts). Without the rotational part two bonded elements that
// counter-rotate like meshing gears load nothing, and a CDE whose bonds are not fully
// triangulated has floppy modes. Dashpots: eta_pn vn along n, eta_ps vt at the common
// point, eta_pr (omega_j - omega_i) on i. Breaks: breaks.hpp (and beta_bending below).
//
// The springs' part is a template over its number type (core/lanes.hpp): the short
// kernel (the scalar and the vector bond loops) runs it for undamped springs clear of
// both break criteria, and the reference law (pore_spring_evaluate: dashpots, breaks) on
// doubles; both are this code, so they give the same bits.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>

#include "core/geometry.hpp"
#include "core/lanes.hpp"
#include "model/energy.hpp"
#include "model/laws/bond/breaks.hpp"
#include "model/laws/bond/pore_spring.hpp"
#include "model/laws/contact/pair_frame.hpp"
#include "model/scene.hpp"

namespace edem {

namespace law {

// The angle from unit vector a to unit vector b, and whether it came from the series. A
// bond's line stays close to its reference direction (advance_turn), so the common case
// is |sin| = |a x b| small with a . b > 0, where the angle is asin(a x b): its series to
// s^7 is exact to round-off for |s| < 1/256 (the first term left out, 35/1152 s^9, is
// below 2e-21 s there), at a tenth of atan2's cost (about 110 instructions). Beyond,
// atan2 on doubles; lanes give the series' mask, and a loop takes a group with a lane
// beyond on doubles.
template <class T>
struct TurnStep {
  T angle;
  Mask<T> series;
};
template <class T>
[[gnu::always_inline]] inline TurnStep<T> turn_step(const V<T, 2>& a, const V<T, 2>& b) {
  const T s = a.x() * b.y() - a.y() * b.x(), c = dot(a, b);
  const Mask<T> series = c > T(0.0) && abs(s) < T(1.0 / 256);
  if constexpr (!is_lanes<T>)
    if (!series) return {std::atan2(s, c), false};
  const T s2 = s * s;
  return {s + s * s2 * (T(1.0 / 6) + s2 * (T(3.0 / 40) + s2 * T(5.0 / 112))), series};
}

// A spring's rest geometry (PoreSpring<2>), in number type T.
template <class T>
struct BondRest {
  T d0, li0, k_r, rot_i0, rot_j0;
};
inline BondRest<double> bond_rest(const PoreSpring<2>& p) {
  return {p.d0, p.li0, p.k_r, p.rot_i0, p.rot_j0};
}

// The stored energy of a spring deformed by (s, u, delta).
template <class T>
[[gnu::always_inline]] inline T bond_energy(const T& k_pn, const T& k_ps, const T& k_r, const T& s,
                                            const T& u, const T& delta) {
  return T(0.5) * k_pn * s * s + T(0.5) * k_ps * u * u + T(0.5) * k_r * delta * delta;
}

// The springs of a spring at centre distance d, along n, its line turned by `turn`
// (advance_turn) and its elements by rot_i and rot_j: the deformation, the tangential
// spring force fs and its part ft = fs d0 / d across the line, the rotational moment mr,
// the stored energy, and what the springs put on the pair (force on i, moments on i, j).
template <class T>
struct BondSprings {
  T stretch, u, delta, fs, ft, mr, elastic;
  V<T, 2> on_i;
  T moment_i, moment_j;
};
template <class T>
[[gnu::always_inline]] inline BondSprings<T> bond_springs(const BondCoef<T>& c,
                                                          const BondRest<T>& s, const T& d,
                                                          const V<T, 2>& n, const T& turn,
                                                          const T& rot_i, const T& rot_j) {
  BondSprings<T> f;
  const T turn_i = rot_i - s.rot_i0, turn_j = rot_j - s.rot_j0;
  const T lj0 = s.d0 - s.li0;
  f.stretch = d - s.d0;
  f.u = s.li0 * (turn - turn_i) + lj0 * (turn - turn_j);
  f.delta = turn_j - turn_i;
  f.fs = c.k_ps * f.u;
  f.ft = f.fs * (s.d0 / d);
  f.mr = s.k_r * f.delta;
  f.elastic = bond_energy(c.k_pn, c.k_ps, s.k_r, f.stretch, f.u, f.delta);
  f.on_i = V<T, 2>(c.k_pn * f.stretch * n + f.ft * V<T, 2>(-n.y(), n.x()));
  f.moment_i = f.fs * s.li0 + f.mr;
  f.moment_j = f.fs * lj0 - f.mr;
  return f;
}
// Whether the short kernel may take it: clear of beta and of the Coulomb line (on the
// springs' own forces, as an undamped spring has no other) by the margin.
template <class T>
[[gnu::always_inline]] inline Mask<T> clear_of_breaks(const BondCoef<T>& c, const BondRest<T>& s,
                                                      const BondSprings<T>& f, const T& d) {
  const T line = coulomb_line(c.cohesion, c.mu, T(-c.k_pn * f.stretch));
  return !((d > c.beta * s.d0) || (abs(f.ft) * T(1 + kBreakScreen) > line));
}

}  // namespace law

inline double bond_turn_step(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return law::turn_step<double>(a, b).angle;
}

// The spring's unwrapped turn now (n: the line's direction now): the turn at its
// reference direction plus the angle from it. Whole turns are kept (an element turned by
// more than pi against its spring must not see the spring relax), provided the line
// turns by less than pi between evaluations.
template <int D>
inline double bond_turn(const PoreSpring<D>& s, const Vec<D>& n) {
  static_assert(D == 2, "the 2-D pore-spring law (3-D: sphere_bond.hpp)");
  return s.turn_ref + bond_turn_step(s.n_ref, n);
}

// The same, with the reference moved to n when the angle from it is beyond the series'
// range: the turn is then the sum of those exact angles (one rounding each) and the
// series term, and a bond that stays within 1/256 rad of its reference is never written.
template <int D>
inline double advance_turn(PoreSpring<D>& s, const Vec<D>& n) {
  static_assert(D == 2, "the 2-D pore-spring law (3-D: sphere_bond.hpp)");
  const auto step = law::turn_step<double>(s.n_ref, n);
  if (step.series) return s.turn_ref + step.angle;
  s.turn_ref += step.angle;
  s.n_ref = n;
  return s.turn_ref;
}

// The forces of an intact spring at the line's turn `turn` (bond_turn), dashpots included.
template <int D>
struct PoreSpringLoad {
  double stretch = 0, u = 0, delta = 0;  // normal stretch, tangential displacement (m), turn
  double fn = 0;                         // normal force, compression positive (spring + dashpot), N
  double fs_spring = 0;                  // tangential spring force k_ps u, N
  double moment_spring = 0;              // rotational spring moment on i, k_pr delta, N m
  double moment = 0;                     // the same with its dashpot, N m
  Vec<D> tangential = Vec<D>::Zero();    // tangential force on i (spring + dashpot), N
  Vec<D> t = Vec<D>::Zero();             // unit tangent
  law::BondSprings<double> springs;      // the springs alone
};

template <int D>
inline PoreSpringLoad<D> pore_spring_load(const PoreSpringSet& p, const PoreSpring<D>& s,
                                          const PairFrame<D>& f, double turn, const Spin<D>& rot_i,
                                          const Spin<D>& rot_j, const Spin<D>& w_i,
                                          const Spin<D>& w_j) {
  static_assert(D == 2, "the 2-D pore-spring law (3-D: sphere_bond.hpp)");
  PoreSpringLoad<D> l;
  l.springs =
      law::bond_springs<double>(law::bond_coef(p), law::bond_rest(s), f.d, f.n, turn, rot_i, rot_j);
  l.stretch = l.springs.stretch, l.u = l.springs.u, l.delta = l.springs.delta;
  l.t = Vec<D>(-f.n.y(), f.n.x());
  l.fn = -p.k_pn * l.stretch - p.eta_pn * f.vn;
  l.fs_spring = l.springs.fs;
  l.tangential = l.springs.ft * l.t + p.eta_ps * f.vt;
  l.moment_spring = l.springs.mr;
  l.moment = l.moment_spring + p.eta_pr * (w_j - w_i);
  return l;
}

// Which criterion, if any, breaks a spring in the state `l` (beta first, then Coulomb).
// F_n and F_s are the pore-spring's own forces, its spring and dashpot parts (not the
// element-spring that may act on the same pair). R: the smaller radius, for beta_bending:
// the optional extreme-fibre criterion, the stretch d - d0 + R |delta| held to beta - 1.
template <int D>
inline std::optional<BreakMode> break_mode(const PoreSpringSet& p, const PoreSpring<D>& s,
                                           const PoreSpringLoad<D>& l, double ratio, double R) {
  if (ratio > p.beta) return BreakMode::Tension;
  if (p.beta_bending && (l.stretch + R * std::abs(l.delta)) > (p.beta - 1) * s.d0)
    return BreakMode::Bending;
  return coulomb_break(coulomb_line(p.cohesion, p.mu, l.fn),
                       [&](double line) { return l.tangential.norm() > line; });
}

// Outcome of one pore-spring evaluation: the springs' force on i and the moments on i
// and j, the dashpots' force on i (it acts at the common point) and moment on i (-it on
// j), or a break.
template <int D>
struct PoreSpringOutcome {
  Vec<D> force_on_i = Vec<D>::Zero();  // springs only
  Spin<D> moment_i = zero_spin<D>(), moment_j = zero_spin<D>();
  Vec<D> dashpot_on_i = Vec<D>::Zero();
  Spin<D> dashpot_moment_i = zero_spin<D>();
  std::optional<BreakLoad> broke;
};

// The reference law (every part, every set): a spring in the frame f, its line turned by
// `turn` (advance_turn). Without `Energy` the stored energy is not added to the tally
// (the simulation sums it only on the steps that read it); a break books what it releases
// either way. R is the smaller radius of the pair (read only with beta_bending).
template <int D, bool Energy = true>
inline PoreSpringOutcome<D> pore_spring_evaluate(const PoreSpringSet& p, PoreSpring<D>& s,
                                                 const PairFrame<D>& f, double turn,
                                                 const Spin<D>& rot_i, const Spin<D>& rot_j,
                                                 const Spin<D>& w_i, const Spin<D>& w_j, double R,
                                                 double dt, SpringTally& tally) {
  static_assert(D == 2, "the 2-D pore-spring law (3-D: sphere_bond.hpp)");
  PoreSpringOutcome<D> out;
  const double ratio = f.d / s.d0;
  const auto load = pore_spring_load(p, s, f, turn, rot_i, rot_j, w_i, w_j);
  const double elastic = load.springs.elastic;

  if (const auto mode = break_mode(p, s, load, ratio, R)) {
    // Its stored energy is released: count it as dissipated by fracture. The spring
    // carried its previous force through half of this step, so what it releases is the
    // mean of the energy stored before the step and the energy it would store now.
    const double before =
        law::bond_energy(p.k_pn, p.k_ps, s.k_r, load.stretch - f.vn * dt,
                         load.u - f.vt.dot(load.t) * dt, load.delta - (w_j - w_i) * dt);
    tally.dissipated += 0.5 * (before + elastic);
    s.intact = false;
    out.broke = BreakLoad{*mode, ratio, load.fn, load.tangential.norm()};
    return out;
  }
  if constexpr (Energy) tally.elastic_pore += elastic;
  out.force_on_i = load.springs.on_i;
  out.moment_i = load.springs.moment_i;
  out.moment_j = load.springs.moment_j;
  // Sets without dashpots (every shipped one) leave them zero, and the caller skips them.
  if (p.damped()) {
    out.dashpot_on_i = p.eta_pn * f.vn * f.n + p.eta_ps * f.vt;
    out.dashpot_moment_i = load.moment - load.moment_spring;
  }
  return out;
}

// One step of a spring: its turn moved on to the frame f, then the reference law.
template <int D, bool Energy = true>
inline PoreSpringOutcome<D> pore_spring_force(const PoreSpringSet& p, PoreSpring<D>& s,
                                              const PairFrame<D>& f, const Spin<D>& rot_i,
                                              const Spin<D>& rot_j, const Spin<D>& w_i,
                                              const Spin<D>& w_j, double R, double dt,
                                              SpringTally& tally) {
  const double turn = advance_turn(s, f.n);
  return pore_spring_evaluate<D, Energy>(p, s, f, turn, rot_i, rot_j, w_i, w_j, R, dt, tally);
}

}  // namespace edem
