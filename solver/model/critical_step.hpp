// The critical time step. Velocity Verlet is stable while dt < 2 / omega_max, omega_max^2
// the largest eigenvalue of M^-1 K of the linearised system (with damping,
// 2 / (sqrt(omega^2 + c^2 / 4) + c / 2), c the largest of M^-1 C). Two bounds; the smaller
// is the critical step that time.safety refers to:
// - assembled: Gershgorin row sums of the mass-scaled stiffness M^-1/2 K M^-1/2 (and of
//   the damping) over every pore-spring (normal, tangential and rotational parts) and
//   every element-spring of a pair touching at set-up, planar walls included. It bounds
//   omega_max of the whole bonded lattice from above, so the step it gives is safe for
//   it (a single-pair estimate is not: a lattice is stiffer than one pair);
// - pair: the stiffest spring on the lightest element, for contacts that form later.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/state.hpp"
#include "model/laws/bond/pore_spring.hpp"
#include "model/scene.hpp"

namespace edem {

// Largest stable step of an oscillator of stiffness k on reduced inverse mass w = 1/m_eff
// with dashpot eta: 2/omega (sqrt(1 + zeta^2) - zeta).
inline double oscillator_critical_dt(double k, double inv_mass, double eta) {
  if (k <= 0) return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(k * inv_mass);
  const double zeta = eta * inv_mass / (2 * omega);
  return 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
}

struct CriticalStep {
  double dt = std::numeric_limits<double>::infinity();  // the smaller of the two below
  double pair_dt = std::numeric_limits<double>::infinity();
  double assembled_dt = std::numeric_limits<double>::infinity();
  double lightest_mass = 0;
  std::string limited_by;  // which bound, and which spring or element sets it
};

// From the scene alone: builds the set-up state and pore-springs.
template <int D>
CriticalStep critical_time_step(const Scene<D>& scene);
// For a set-up state and its pore-springs (intact ones count).
template <int D>
CriticalStep critical_time_step(const Scene<D>& scene, const State<D>& state,
                                PoreSpringView<D> springs);

// The exact undamped critical step 2 / omega_max of the linearised set-up system, from
// the dense eigenvalues of M^-1/2 K M^-1/2 over the same springs as the assembled bound:
// for tests and small scenes (O(N^3)).
template <int D>
double dense_critical_dt(const Scene<D>& scene, const State<D>& state, PoreSpringView<D> springs);

// Zero-energy internal modes of each group's bond stiffness at set-up, beyond the 3 rigid
// motions of a free body in 2-D: the pore-springs whose two elements both carry the
// group's label, linearised. 0 for a rigid CDE; a linkage (a chain or ring bonded without
// moment) has more. label_of: per element, in [0, labels) or -1 (in no group; e.g. CDE
// labels, or bodies from find_bodies). Groups of more than max_size elements are not
// counted (-1): the count is a dense eigenvalue problem.
template <int D>
std::vector<int> floppy_modes(const Scene<D>& scene, const State<D>& state,
                              PoreSpringView<D> springs, const std::vector<int>& label_of,
                              int labels, std::size_t max_size);

}  // namespace edem
