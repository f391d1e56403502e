// Explicit integration of eqs. (1) and (2) by the leapfrog scheme in its
// kick-drift-kick form (velocity Verlet): second order, symplectic without damping, the
// same positions as central differences, and velocities at whole steps for the energies.
// Velocity-dependent forces (dashpots, global damping) use the half-step velocity.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace edem {

// Largest stable step of an oscillator of stiffness k on reduced inverse mass w = 1/m_eff
// with dashpot eta: 2/omega (sqrt(1 + zeta^2) - zeta).
inline double oscillator_critical_dt(double k, double inv_mass, double eta) {
  if (k <= 0) return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(k * inv_mass);
  const double zeta = eta * inv_mass / (2 * omega);
  return 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
}

}  // namespace edem
