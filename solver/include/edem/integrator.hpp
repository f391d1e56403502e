// Explicit integration of eqs. (1) and (2) by the leapfrog scheme in its
// kick-drift-kick form (velocity Verlet): second order, symplectic without damping, the
// same positions as central differences, and velocities at whole steps for the energies.
// Velocity-dependent forces (dashpots, global damping) use the half-step velocity.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "edem/element_spring.hpp"
#include "edem/scene.hpp"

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
  double dt = std::numeric_limits<double>::infinity();
  double lightest_mass = 0;
  std::string limited_by;  // which spring sets it
};

// The critical time step of the stiffest spring on the lightest mobile element, for a
// pair of such elements: normal modes see 1/m + 1/m, tangential modes also the two
// rotations, r^2/I each. A bonded pair in contact has its element-spring and its
// pore-spring in parallel, so their stiffnesses (and dashpots) add. A lattice can be
// stiffer than one pair: dt_safety covers that.
template <int D>
CriticalStep critical_time_step(const Scene<D>& scene) {
  CriticalStep out;
  double m = std::numeric_limits<double>::infinity(), r = 0;
  for (const auto& e : scene.elements) {
    if (e.wall) continue;
    const double me = Dim<D>::mass(scene.materials[e.material].rho, e.r);
    if (me < m) m = me, r = e.r;
  }
  if (!std::isfinite(m)) return out;
  out.lightest_mass = m;

  struct Stiffest {
    double k = 0, eta = 0;
    std::string name;
  } contact_n, contact_t, pore_n, pore_t;
  auto keep = [](Stiffest& s, double k, double eta, const std::string& name) {
    if (k > s.k || (k == s.k && eta > s.eta)) s = {k, eta, name};
  };
  for (const auto& a : scene.materials)
    for (const auto& b : scene.materials) {
      const auto law = ContactLaw::between(a, b);
      const std::string name = a.name == b.name ? a.name : a.name + "/" + b.name;
      keep(contact_n, law.kn, law.eta_n, "element-spring " + name);
      keep(contact_t, law.ks, law.eta_s, "element-spring " + name);
    }
  if (!scene.pore_spring_rules.empty())
    for (const auto& p : scene.pore_spring_sets) {
      keep(pore_n, p.k_pn, p.eta_pn, "pore-spring " + p.name);
      keep(pore_t, p.k_ps, p.eta_ps, "pore-spring " + p.name);
    }
  auto consider = [&](const Stiffest& c, const Stiffest& p, double inv, const char* mode) {
    const double dt = oscillator_critical_dt(c.k + p.k, inv, c.eta + p.eta);
    if (dt < out.dt)
      out.dt = dt,
      out.limited_by = std::string(mode) + ": " + c.name + (p.k > 0 ? " + " + p.name : "");
  };
  consider(contact_n, pore_n, 2 / m, "normal");
  consider(contact_t, pore_t, 2 / m + 2 * r * r / Dim<D>::inertia(m, r), "tangential");
  return out;
}

}  // namespace edem
