// Pore-springs (paper Sec. 2, Meguro's model): bonds between element pairs with normal
// and tangential springs and dashpots, acting in tension and compression. The
// tangential force acts at the pair's common point, so a bonded cluster (a CDE)
// transmits moments and turns as one body. Fracture is checked every step: normal by
// the critical ratio beta of centre distance to initial distance, tangential by
// Coulomb's |F_s| > C_EDEM + mu F_n (compression positive). A broken spring is gone.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "edem/element_spring.hpp"
#include "edem/energy.hpp"
#include "edem/scene.hpp"
#include "edem/state.hpp"

namespace edem {

template <int D>
struct PoreSpring {
  int i = 0, j = 0;
  int set = 0;
  double d0 = 0;               // centre distance when the spring was made
  double li0 = 0, lj0 = 0;     // lever arms of the common point then (li0 + lj0 = d0)
  Vec<D> n0 = Vec<D>::Zero();  // direction from i to j then
  Spin<D> rot_i0 = zero_spin<D>(), rot_j0 = zero_spin<D>();  // element rotations then
  Spin<D> turn = zero_spin<D>();  // turn of the line of centres since then, unwrapped
  bool intact = true;
};

enum class BreakMode { Tension, Shear };
inline const char* to_string(BreakMode m) { return m == BreakMode::Tension ? "tension" : "shear"; }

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
// and j, the dashpots' force on i (it acts at the common point), or a break.
template <int D>
struct PoreSpringOutcome {
  Vec<D> force_on_i = Vec<D>::Zero();  // springs only
  Spin<D> moment_i = zero_spin<D>(), moment_j = zero_spin<D>();
  Vec<D> dashpot_on_i = Vec<D>::Zero();
  std::optional<BreakEvent> broke;
};

// a reduced to [-pi, pi]. remainder(a, 2 pi) is a itself for |a| < pi (the quotient
// rounds to 0), the common case of a step's turn: the library call is made only beyond.
inline double wrap_angle(double a) {
  return std::abs(a) < std::numbers::pi ? a : std::remainder(a, 2 * std::numbers::pi);
}

// The tangential spring is elastic, not incremental: in 2-D the tangential displacement
// of the common point is a function of the state,
//   u = li0 (dphi - dtheta_i) + lj0 (dphi - dtheta_j),
// with dphi the (unwrapped) turn of the line of centres and dtheta the elements' turns
// since the spring was made. Forces and moments are the derivatives of U = k_ps u^2 / 2: force
// k_ps u d0 / d along the tangent, moments k_ps u li0 and k_ps u lj0. A rigid turn of the
// pair leaves u unchanged, so momentum and angular momentum are exact and, undamped, the
// energy has no drift (an incremental spring, rotated into the tangent plane each step,
// drifts). 3-D needs its own form (rotation vectors); it is not built yet.
// The forces of an intact spring in its current state (s.turn as last updated).
template <int D>
struct PoreSpringLoad {
  double stretch = 0, u = 0;           // normal stretch and tangential displacement, m
  double fn = 0;                       // normal force, compression positive (spring + dashpot), N
  double fs_spring = 0;                // tangential spring force k_ps u, N
  Vec<D> tangential = Vec<D>::Zero();  // tangential force on i (spring + dashpot), N
  Vec<D> t = Vec<D>::Zero();           // unit tangent
};

template <int D>
inline PoreSpringLoad<D> pore_spring_load(const PoreSpringSet& p, const PoreSpring<D>& s,
                                          const PairFrame<D>& f, const Spin<D>& rot_i,
                                          const Spin<D>& rot_j) {
  PoreSpringLoad<D> l;
  l.stretch = f.d - s.d0;
  l.t = Vec<D>(-f.n.y(), f.n.x());
  l.u = s.li0 * (s.turn - (rot_i - s.rot_i0)) + s.lj0 * (s.turn - (rot_j - s.rot_j0));
  l.fn = -p.k_pn * l.stretch - p.eta_pn * f.vn;
  l.fs_spring = p.k_ps * l.u;
  l.tangential = l.fs_spring * (s.d0 / f.d) * l.t + p.eta_ps * f.vt;
  return l;
}

// Without `Energy` the stored energy is not added to the tally (the simulation sums it
// only on the steps that read it); a break books what it releases either way.
template <int D, bool Energy = true>
inline PoreSpringOutcome<D> pore_spring_force(const PoreSpringSet& p, PoreSpring<D>& s,
                                              const PairFrame<D>& f, const Spin<D>& rot_i,
                                              const Spin<D>& rot_j, double dt, SpringTally& tally) {
  static_assert(D == 2, "pore-spring tangential law is 2-D only so far");
  PoreSpringOutcome<D> out;
  const double ratio = f.d / s.d0;
  // Unwrapped: a step turns the line of centres by far less than pi, so adding each
  // step's wrapped increment keeps whole turns (an element turned by more than pi against
  // its spring must not see the spring relax).
  s.turn += wrap_angle(std::atan2(cross(s.n0, f.n), s.n0.dot(f.n)) - s.turn);
  const auto load = pore_spring_load(p, s, f, rot_i, rot_j);
  const double stretch = load.stretch, u = load.u, fn = load.fn, fs_spring = load.fs_spring;
  const Vec<D>& t = load.t;
  const Vec<D>& tangential = load.tangential;
  const double elastic = 0.5 * p.k_pn * stretch * stretch + 0.5 * p.k_ps * u * u;

  std::optional<BreakMode> mode;
  if (ratio > p.beta)
    mode = BreakMode::Tension;
  else if (tangential.norm() > p.cohesion + p.mu * fn)
    mode = BreakMode::Shear;
  if (mode) {
    // Its stored energy is released: count it as dissipated by fracture. The spring
    // carried its previous force through half of this step, so what it releases is the
    // mean of the energy stored before the step and the energy it would store now.
    const double stretch_before = stretch - f.vn * dt;
    const double u_before = u - f.vt.dot(t) * dt;
    const double before =
        0.5 * p.k_pn * stretch_before * stretch_before + 0.5 * p.k_ps * u_before * u_before;
    tally.dissipated += 0.5 * (before + elastic);
    s.intact = false;
    BreakEvent e;
    e.i = s.i;
    e.j = s.j;
    e.set = s.set;
    e.mode = *mode;
    e.ratio = ratio;
    e.fn = fn;
    e.fs = tangential.norm();
    out.broke = e;
    return out;
  }
  if constexpr (Energy) tally.elastic_pore += elastic;
  out.force_on_i = p.k_pn * stretch * f.n + fs_spring * (s.d0 / f.d) * t;
  out.moment_i = fs_spring * s.li0;
  out.moment_j = fs_spring * s.lj0;
  // Sets without dashpots (every shipped one) leave it zero, and the caller skips it.
  if (p.damped()) out.dashpot_on_i = p.eta_pn * f.vn * f.n + p.eta_ps * f.vt;
  return out;
}

// Pore-springs made at set-up from the scene's rules (first matching rule wins) and
// explicit lists. Throws ConfigError naming the rule for a listed pair that is unknown.
template <int D>
std::vector<PoreSpring<D>> make_pore_springs(const Scene<D>& scene, const State<D>& state);

}  // namespace edem
