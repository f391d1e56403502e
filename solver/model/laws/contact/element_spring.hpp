// The element-spring at a contact (paper Sec. 2): a linear normal spring and dashpot
// acting while the elements overlap, and an incremental tangential spring and dashpot
// limited by a Coulomb slider (Cundall-Strack); no rolling or twisting resistance yet.
// The one line below composes it from its slots (contact_model.hpp); everything that
// evaluates an element-spring (the scalar and vector pair loops, the planar walls, the
// outputs, the critical step) runs this model.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "model/laws/contact/contact_model.hpp"
#include "model/laws/contact/coulomb_friction.hpp"
#include "model/laws/contact/linear_normal.hpp"
#include "model/laws/contact/off.hpp"
#include "model/laws/contact/pair_frame.hpp"
#include "model/laws/contact/viscous_damping.hpp"

namespace edem {

using ElementSpring = law::ContactModel<law::LinearNormal, law::ViscousDamping,
                                        law::CoulombFriction, law::NoRolling, law::NoTwisting>;
// A pair of materials' coefficients, and a contact's history.
using ContactCoef = ElementSpring::Coef<double>;
template <int D>
using ContactHistory = ElementSpring::History<double, D>;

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
inline ContactFractions contact_fractions(double overlap, double vn_full, double vn_half,
                                          double dt) {
  ContactFractions c;
  const double rate = std::abs(vn_full) * dt;  // overlap change over one step
  if (overlap < 0.5 * rate) c.cell = std::clamp(0.5 + overlap / rate, 0.0, 1.0);
  const double before = overlap + vn_half * dt;  // the overlap at t - dt
  if (before < 0) c.step = overlap > 0 ? overlap / (overlap - before) : 0.0;
  return c;
}

// The law on PairFrames, as vectors (planar walls, outputs and tests): the tangential
// spring grows with `f`'s (half-step) velocity, the dashpots act on `dash`'s, with the
// contact fractions `c` (2-D; 3-D runs the half-step scheme, f's velocities whole).
// Returns the force on i and sets `dashpot` to the dashpots' share; adds the stored
// energy to `elastic` and the slip to `dissipated`; `h` is the contact's history.
template <int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(const ContactCoef& law, double overlap,
                                                          const PairFrame<D>& f,
                                                          const PairFrame<D>& dash,
                                                          ContactFractions c, double dt,
                                                          ContactHistory<D>& h, double& elastic,
                                                          double& dissipated, Vec<D>& dashpot) {
  law::ContactMotion<double, D> k;
  law::ContactForce<double, D> out;
  k.n = f.n;
  if constexpr (D == 2) {
    const Vec<D> t(-f.n.y(), f.n.x());
    k.overlap = std::max(overlap, 0.0), k.vn = dash.vn;
    k.vt = dash.vt.dot(t), k.vt_spring = f.vt.dot(t);
    out = ElementSpring::evaluate(law, k, dt, law::Fractions<double>{c.cell, c.step}, h);
  } else {
    k.overlap = overlap, k.vn = f.vn, k.vt = f.vt, k.vt_spring = f.vt;
    out = ElementSpring::evaluate(law, k, dt, law::Whole{}, h);
  }
  elastic += out.stored_normal;
  if (out.slip) dissipated += out.slipped;
  elastic += out.stored_tangential;
  dashpot = dashpot_on_i<double, D>(out, f.n);
  return force_on_i<double, D>(out, f.n);
}
// The half-step scheme: one frame for both, whole steps.
template <int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(const ContactCoef& law, double overlap,
                                                          const PairFrame<D>& f, double dt,
                                                          ContactHistory<D>& h, double& elastic,
                                                          double& dissipated, Vec<D>& dashpot) {
  return element_spring_force<D>(law, overlap, f, f, ContactFractions{}, dt, h, elastic, dissipated,
                                 dashpot);
}

}  // namespace edem
