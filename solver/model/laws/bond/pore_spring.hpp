// Pore-springs (paper Sec. 2, Meguro's model): bonds between element pairs with normal,
// tangential and rotational springs and dashpots, acting in tension and compression. The
// tangential force acts at the pair's common point and the rotational spring resists the
// pair's relative rotation, so a bonded cluster (a CDE) transmits moments and turns as
// one body. Fracture is checked every step: normal by the critical ratio beta of centre
// distance to initial distance, tangential by Coulomb's |F_s| > C_EDEM + mu F_n
// (compression positive). A broken spring is gone.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "core/state.hpp"
#include "model/energy.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"
#include "model/stiffness.hpp"

namespace edem {

// 80 bytes in 2-D (static_assert below), read in order by the bond loop.
template <int D>
struct PoreSpring {
  int i = 0, j = 0;
  int set = 0;
  bool intact = true;
  // The reference direction from i to j (when made: then), and the line's unwrapped turn
  // at it: the turn now is turn_ref plus the angle from n_ref (bond_turn). The reference
  // moves only when that angle leaves the series' range, so a step reads the spring and
  // most steps write nothing back. n_ref, on its 16-byte boundary, needs no padding.
  Vec<D> n_ref = Vec<D>::Zero();
  double d0 = 0;   // centre distance when the spring was made
  double li0 = 0;  // lever arm of i to the common point then (j's is d0 - li0)
  double k_r = 0;  // rotational stiffness, N m/rad (the set's, resolved)
  Spin<D> rot_i0 = zero_spin<D>(), rot_j0 = zero_spin<D>();  // element rotations then
  Spin<D> turn_ref = zero_spin<D>();  // turn of the line of centres at n_ref, unwrapped
  // j's lever arm then: as computed when the spring was made (li0 + lj0 = d0 exactly).
  double lj0() const { return d0 - li0; }
};
static_assert(sizeof(PoreSpring<2>) == 80);

// Between spheres (3-D; the law is in sphere_bond.hpp). Each element carries a copy of
// the bond's frame from when it was made (e1 along the line of centres then): element
// i's copy now is the rotation q_i frame_i, so a frame turns with its element and the
// law reads the pair's relative rotation, and the line's turn relative to each, from the
// two copies and the line now.
template <>
struct PoreSpring<3> {
  int i = 0, j = 0;
  int set = 0;
  bool intact = true;
  double d0 = 0;    // centre distance when made
  double li0 = 0;   // lever arm of i to the common point then (j's is d0 - li0)
  double k_pb = 0;  // bending stiffness, N m/rad (the set's, resolved)
  double k_pt = 0;  // twisting stiffness, N m/rad (the set's, resolved)
  Eigen::Quaterniond frame_i = Eigen::Quaterniond::Identity();  // q_i(made)^-1 f
  Eigen::Quaterniond frame_j = Eigen::Quaterniond::Identity();  // q_j(made)^-1 f
  double lj0() const { return d0 - li0; }
};

// For the time-step bound: a pore-spring's modes, the set's normal and shear springs and
// dashpots, and moment springs kr (2-D: rotational; 3-D: bending) and kt (3-D: twisting),
// each with the set's eta_pr.
template <int D>
PairStiffness pore_spring_modes(const PoreSpringSet& set, double kr, double kt) {
  PairStiffness law{{set.k_pn, set.eta_pn}, {set.k_ps, set.eta_ps}, {kr, set.eta_pr}, {}};
  if constexpr (D == 3) law.twist = {kt, set.eta_pr};
  return law;
}
// Those of a spring as it was made (its moment stiffnesses resolved per spring) ...
inline PairStiffness pore_spring_stiffness(const PoreSpringSet& set, const PoreSpring<2>& p) {
  return pore_spring_modes<2>(set, p.k_r, 0);
}
inline PairStiffness pore_spring_stiffness(const PoreSpringSet& set, const PoreSpring<3>& p) {
  return pore_spring_modes<3>(set, p.k_pb, p.k_pt);
}
// ... and of a spring of `set` between radii ri and rj, as make_pore_springs resolves it
// (the pair estimate of the critical step, before any spring exists).
template <int D>
PairStiffness pore_spring_stiffness(const PoreSpringSet& set, double ri, double rj) {
  if constexpr (D == 2) return pore_spring_modes<2>(set, set.rotational_stiffness(ri, rj), 0);
  return pore_spring_modes<3>(set, set.bending_stiffness(ri, rj), set.twisting_stiffness(ri, rj));
}

// Pore-springs read in place from any contiguous array (D deduced from the other
// arguments).
template <int D>
using PoreSpringView = std::type_identity_t<std::span<const PoreSpring<D>>>;

// Why a pore-spring broke. The paper's two criteria give three modes, told apart by
// which force decided: `tension`, d / d0 > beta; `shear`, the Coulomb line
// |F_s| > C + mu F_n with C + mu F_n >= 0, so the tangential force decided; `apex`, the
// same line passed in tension beyond its apex (F_n < -C / mu), where it holds with no
// tangential force at all: a tensile break at C / mu, not a shear one. `bending`: the
// optional extreme-fibre criterion (beta_bending).
enum class BreakMode { Tension, Shear, Apex, Bending };
inline const char* to_string(BreakMode m) {
  switch (m) {
    case BreakMode::Tension:
      return "tension";
    case BreakMode::Shear:
      return "shear";
    case BreakMode::Apex:
      return "apex";
    case BreakMode::Bending:
      return "bending";
  }
  return "?";
}
inline constexpr BreakMode kBreakModes[] = {BreakMode::Tension, BreakMode::Shear, BreakMode::Apex,
                                            BreakMode::Bending};

struct BreakEvent {
  double time = 0;
  std::int64_t step = 0;
  std::size_t spring = 0;
  int i = 0, j = 0, set = 0;
  BreakMode mode = BreakMode::Tension;
  double ratio = 0;  // d / d0 at the break
  double fn = 0;     // normal force, compression positive, N
  double fs = 0;     // tangential force magnitude, N
};

// Outcome of one pore-spring evaluation: the springs' force on i and the moments on i
// and j, the dashpots' force on i (it acts at the common point) and moment on i (-it on
// j), or a break.
template <int D>
struct PoreSpringOutcome {
  Vec<D> force_on_i = Vec<D>::Zero();  // springs only
  Spin<D> moment_i = zero_spin<D>(), moment_j = zero_spin<D>();
  Vec<D> dashpot_on_i = Vec<D>::Zero();
  Spin<D> dashpot_moment_i = zero_spin<D>();
  std::optional<BreakEvent> broke;
};

// a reduced to [-pi, pi]. remainder(a, 2 pi) is a itself for |a| < pi (the quotient
// rounds to 0), the common case: the library call is made only beyond.
inline double wrap_angle(double a) {
  return std::abs(a) < std::numbers::pi ? a : std::remainder(a, 2 * std::numbers::pi);
}

// The angle from unit vector a to unit vector b, in (-pi, pi], and whether it came from
// the series. A bond's line stays close to its reference direction (advance_turn), so the
// common case is |sin| = |a x b| small with a . b > 0, where the angle is asin(a x b):
// its series to s^7 is exact to round-off for |s| < 1/256 (the first term left out,
// 35/1152 s^9, is below 2e-21 s there), at a tenth of atan2's cost (about 110
// instructions). Beyond, atan2.
struct TurnStep {
  double angle;
  bool series;
};
inline TurnStep turn_step(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double s = a.x() * b.y() - a.y() * b.x(), c = a.dot(b);
  if (!(c > 0 && std::abs(s) < 1.0 / 256)) return {std::atan2(s, c), false};
  const double s2 = s * s;
  return {s + s * s2 * (1.0 / 6 + s2 * (3.0 / 40 + s2 * (5.0 / 112))), true};
}
inline double bond_turn_step(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return turn_step(a, b).angle;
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
  const TurnStep step = turn_step(s.n_ref, n);
  if (step.series) return s.turn_ref + step.angle;
  s.turn_ref += step.angle;
  s.n_ref = n;
  return s.turn_ref;
}

// Every part is elastic in total form, not incremental: in 2-D, with dphi the (unwrapped)
// turn of the line of centres and dtheta the elements' turns since the spring was made,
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
// point, eta_pr (omega_j - omega_i) on i. Between spheres: sphere_bond.hpp.
// The forces of an intact spring at the line's turn `turn` (bond_turn).
template <int D>
struct PoreSpringLoad {
  double stretch = 0, u = 0, delta = 0;  // normal stretch, tangential displacement (m), turn
  double fn = 0;                         // normal force, compression positive (spring + dashpot), N
  double fs_spring = 0;                  // tangential spring force k_ps u, N
  double moment_spring = 0;              // rotational spring moment on i, k_pr delta, N m
  double moment = 0;                     // the same with its dashpot, N m
  Vec<D> tangential = Vec<D>::Zero();    // tangential force on i (spring + dashpot), N
  Vec<D> t = Vec<D>::Zero();             // unit tangent
};

template <int D>
inline PoreSpringLoad<D> pore_spring_load(const PoreSpringSet& p, const PoreSpring<D>& s,
                                          const PairFrame<D>& f, double turn, const Spin<D>& rot_i,
                                          const Spin<D>& rot_j, const Spin<D>& w_i,
                                          const Spin<D>& w_j) {
  PoreSpringLoad<D> l;
  const double turn_i = rot_i - s.rot_i0, turn_j = rot_j - s.rot_j0;
  l.stretch = f.d - s.d0;
  l.t = Vec<D>(-f.n.y(), f.n.x());
  l.u = s.li0 * (turn - turn_i) + s.lj0() * (turn - turn_j);
  l.delta = turn_j - turn_i;
  l.fn = -p.k_pn * l.stretch - p.eta_pn * f.vn;
  l.fs_spring = p.k_ps * l.u;
  l.tangential = l.fs_spring * (s.d0 / f.d) * l.t + p.eta_ps * f.vt;
  l.moment_spring = s.k_r * l.delta;
  l.moment = l.moment_spring + p.eta_pr * (w_j - w_i);
  return l;
}

// Which criterion, if any, breaks a spring in the state `l` (beta first, then Coulomb).
// F_n and F_s are the pore-spring's own forces, its spring and dashpot parts (not the
// element-spring that may act on the same pair). R: the smaller radius, for beta_bending.
template <int D>
inline std::optional<BreakMode> break_mode(const PoreSpringSet& p, const PoreSpring<D>& s,
                                           const PoreSpringLoad<D>& l, double ratio, double R) {
  if (ratio > p.beta) return BreakMode::Tension;
  if (p.beta_bending && (l.stretch + R * std::abs(l.delta)) > (p.beta - 1) * s.d0)
    return BreakMode::Bending;
  const double line = p.cohesion + p.mu * l.fn;
  if (l.tangential.norm() > line) return line < 0 ? BreakMode::Apex : BreakMode::Shear;
  return std::nullopt;
}

// The reference law (every part, every set): a spring in the frame f, its line turned by
// `turn` (advance_turn). Without `Energy` the stored energy is not added to the tally
// (the simulation sums it only on the steps that read it); a break books what it releases
// either way. R is the smaller radius of the pair (read only with beta_bending). The
// simulation's hot loop evaluates undamped springs far from breaking with the same
// operations in a shorter kernel, tested against this one.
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
  const double stretch = load.stretch, u = load.u, delta = load.delta;
  const double elastic =
      0.5 * p.k_pn * stretch * stretch + 0.5 * p.k_ps * u * u + 0.5 * s.k_r * delta * delta;

  if (const auto mode = break_mode(p, s, load, ratio, R)) {
    // Its stored energy is released: count it as dissipated by fracture. The spring
    // carried its previous force through half of this step, so what it releases is the
    // mean of the energy stored before the step and the energy it would store now.
    const double stretch_before = stretch - f.vn * dt;
    const double u_before = u - f.vt.dot(load.t) * dt;
    const double delta_before = delta - (w_j - w_i) * dt;
    const double before = 0.5 * p.k_pn * stretch_before * stretch_before +
                          0.5 * p.k_ps * u_before * u_before +
                          0.5 * s.k_r * delta_before * delta_before;
    tally.dissipated += 0.5 * (before + elastic);
    s.intact = false;
    BreakEvent e;
    e.i = s.i;
    e.j = s.j;
    e.set = s.set;
    e.mode = *mode;
    e.ratio = ratio;
    e.fn = load.fn;
    e.fs = load.tangential.norm();
    out.broke = e;
    return out;
  }
  if constexpr (Energy) tally.elastic_pore += elastic;
  out.force_on_i = p.k_pn * stretch * f.n + load.fs_spring * (s.d0 / f.d) * load.t;
  out.moment_i = load.fs_spring * s.li0 + load.moment_spring;
  out.moment_j = load.fs_spring * s.lj0() - load.moment_spring;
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
