// Pore-springs (paper Sec. 2, Meguro's model): bonds between element pairs with normal
// and tangential springs and dashpots, acting in tension and compression. The
// tangential force acts at the pair's common point, so a bonded cluster (a CDE)
// transmits moments and turns as one body. Fracture is checked every step: normal by
// the critical ratio beta of centre distance to initial distance, tangential by
// Coulomb's |F_s| > C_EDEM + mu F_n (compression positive). A broken spring is gone.
#pragma once

#include <cstdint>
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
  Vec<D> ft = Vec<D>::Zero();  // tangential spring force on i (history)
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

// Outcome of one pore-spring evaluation: the force on i, or a break (no force).
template <int D>
struct PoreSpringOutcome {
  Vec<D> force_on_i = Vec<D>::Zero();
  Vec<D> dashpot_on_i = Vec<D>::Zero();  // the dashpots' part of force_on_i
  std::optional<BreakEvent> broke;
};

template <int D>
inline PoreSpringOutcome<D> pore_spring_force(const PoreSpringSet& p, PoreSpring<D>& s,
                                              const PairFrame<D>& f, double dt,
                                              SpringTally& tally) {
  PoreSpringOutcome<D> out;
  const double ratio = f.d / s.d0;
  const double stretch = f.d - s.d0;
  Vec<D> ft = rotate_into_tangent_plane(s.ft, f.n) + p.k_ps * dt * f.vt;
  const double fn = -p.k_pn * stretch - p.eta_pn * f.vn;  // compression positive
  const Vec<D> tangential = ft + p.eta_ps * f.vt;
  const double elastic =
      0.5 * p.k_pn * stretch * stretch + (p.k_ps > 0 ? 0.5 * ft.squaredNorm() / p.k_ps : 0.0);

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
    const double before = 0.5 * p.k_pn * stretch_before * stretch_before +
                          (p.k_ps > 0 ? 0.5 * s.ft.squaredNorm() / p.k_ps : 0.0);
    tally.dissipated += 0.5 * (before + elastic);
    s.intact = false;
    s.ft.setZero();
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
  s.ft = ft;
  tally.elastic_pore += elastic;
  out.force_on_i = -fn * f.n + tangential;
  out.dashpot_on_i = p.eta_pn * f.vn * f.n + p.eta_ps * f.vt;
  return out;
}

// Pore-springs made at set-up from the scene's rules (first matching rule wins) and
// explicit lists. Throws ConfigError naming the rule for a listed pair that is unknown.
template <int D>
std::vector<PoreSpring<D>> make_pore_springs(const Scene<D>& scene, const State<D>& state);

}  // namespace edem
