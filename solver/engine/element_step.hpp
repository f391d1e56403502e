// One element's share of the step's first pass (paper eqs. 1, 2: explicit integration by
// the leapfrog scheme in its kick-drift-kick form, velocity Verlet: second order,
// symplectic without damping, the same positions as central differences, and velocities
// at whole steps for the energies). Velocity-dependent forces (dashpots, global damping)
// use the half-step velocity. A template over the number type (core/lanes.hpp): the
// scalar pass (Simulation::open_elements) runs it on doubles, the vector pass
// (engine/simd/element_loops.hpp) on lanes, four elements at a time; the same bits.
#pragma once

#include <cmath>

#include "core/geometry.hpp"
#include "core/lanes.hpp"
#include "core/rotation.hpp"

namespace edem::law {

template <class T, int D>
[[gnu::always_inline]] inline T axial_dot(const Axial<T, D>& a, const Axial<T, D>& b) {
  if constexpr (D == 2)
    return a * b;
  else
    return dot(a, b);
}

// A half-step's velocity increments of an element from its force and moment sums (the
// same for both halves of a step: the force is sampled once): dt/2 (F / m + g),
// dt/2 M / I.
template <class T, int D>
struct Increments {
  V<T, D> dv;
  Axial<T, D> dw;
};
template <class T, int D>
[[gnu::always_inline]] inline Increments<T, D> increments(const V<T, D>& force,
                                                          const Axial<T, D>& moment,
                                                          const T& inv_mass, const T& inv_inertia,
                                                          const V<T, D>& g, const T& half) {
  return {V<T, D>(half * (inv_mass * force + g)), Axial<T, D>(half * inv_inertia * moment)};
}

// A half-kick of the velocities by the increments; returns the kinetic energy the dashpot
// forces take out, exactly: velocity Verlet changes KE by (dt/2) F . (v_before + v_after) / 2.
template <class T, int D>
[[gnu::always_inline]] inline T kick(V<T, D>& v, Axial<T, D>& w, const Increments<T, D>& inc,
                                     const V<T, D>& dashpot_force,
                                     const Axial<T, D>& dashpot_moment, const T& half,
                                     bool dashpots) {
  const V<T, D> v0 = v;
  const Axial<T, D> w0 = w;
  v = V<T, D>(v + inc.dv);
  w = Axial<T, D>(w + inc.dw);
  if (!dashpots) return T(0.0);
  return T(-0.5) * half *
         (dot(dashpot_force, V<T, D>(v0 + v)) +
          axial_dot<T, D>(dashpot_moment, Axial<T, D>(w0 + w)));
}

// The mass-proportional damping of eqs. (1), (2) as its exact solution, v *= exp(-C/m
// dt/2), around the velocity-Verlet step (Strang splitting: second order); returns the
// kinetic energy it took, which is what it dissipates. fv, fw: the factors exp(-C/m dt/2)
// and exp(-D/I dt/2); I the element's inertia.
template <class T, int D>
[[gnu::always_inline]] inline T damp(V<T, D>& v, Axial<T, D>& w, const T& mass, const T& inertia,
                                     const T& fv, const T& fw) {
  const T ke_v = mass * squared_norm(v);
  const T ke_w = axial_dot<T, D>(w, w) * inertia;
  v = V<T, D>(v * fv);
  w = Axial<T, D>(w * fw);
  return T(0.5) * (ke_v * (T(1.0) - fv * fv) + ke_w * (T(1.0) - fw * fw));
}

// The drift over dt at the new velocity, and the largest step and drift since the list
// was built (squared; std::max's order). Returns whether the rotation was in its series.
template <class T, int D>
[[gnu::always_inline]] inline Mask<T> drift(V<T, D>& x, Orientation<T, D>& q, const V<T, D>& v,
                                            const Axial<T, D>& w, const V<T, D>& x_at_build,
                                            const T& dt, T& step2, T& disp2) {
  const V<T, D> dx = dt * v;
  x = V<T, D>(x + dx);
  step2 = max(step2, squared_norm(dx));
  const Mask<T> in_series = advance_rotation<T>(q, w, dt);
  disp2 = max(disp2, squared_norm(V<T, D>(x - x_at_build)));
  return in_series;
}

}  // namespace edem::law
