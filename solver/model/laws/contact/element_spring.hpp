// The element-spring at a contact (paper Sec. 2): a linear normal spring and dashpot
// acting while the elements overlap, and an incremental tangential spring and dashpot
// limited by a Coulomb slider (Cundall-Strack).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "model/energy.hpp"
#include "model/scene.hpp"
#include "model/stiffness.hpp"

namespace edem {

struct ContactLaw {
  double kn = 0, ks = 0, eta_n = 0, eta_s = 0, mu = 0;
  double inv_ks = 0;  // 1 / k_es (0 without a tangential spring): no division per contact

  ContactLaw() = default;
  ContactLaw(double kn_, double ks_, double eta_n_, double eta_s_, double mu_)
      : kn(kn_), ks(ks_), eta_n(eta_n_), eta_s(eta_s_), mu(mu_), inv_ks(ks_ > 0 ? 1 / ks_ : 0) {}

  // Two parameter sets in contact: the arithmetic mean of each coefficient (equal sets
  // give that set's values exactly). A documented choice; the paper uses one set a pair.
  static ContactLaw between(const Material& a, const Material& b) {
    return {0.5 * (a.k_en + b.k_en), 0.5 * (a.k_es + b.k_es), 0.5 * (a.eta_en + b.eta_en),
            0.5 * (a.eta_es + b.eta_es), 0.5 * (a.mu + b.mu)};
  }

  // For the time-step bound: the normal spring and dashpot, and the tangential ones (the
  // slider only softens the contact). No moment is carried.
  PairStiffness stiffness() const { return {{kn, eta_n}, {ks, eta_s}, {}, {}}; }
};

// Relative motion of a pair at its common point c, which lies on the line of centres
// midway across the overlap (or gap). Both forces act at c, so the pair's moments
// balance exactly: angular momentum is conserved to round-off.
template <int D>
struct PairFrame {
  Vec<D> n;       // unit normal from element i to element j (or from the wall to i)
  double d;       // centre distance
  double li, lj;  // lever arms |c - x_i|, |c - x_j|; li + lj = d
  double vn;      // normal relative velocity, > 0 when separating
  Vec<D> vt;      // tangential velocity of j's material point at c relative to i's
};

template <int D>
inline PairFrame<D> pair_frame(const Vec<D>& xi, const Vec<D>& xj, const Vec<D>& vi,
                               const Vec<D>& vj, const Spin<D>& wi, const Spin<D>& wj, double ri,
                               double rj) {
  PairFrame<D> f;
  const Vec<D> dx = xj - xi;
  f.d = dx.norm();
  if constexpr (D == 3) {
    f.n = dx * (1 / f.d);  // one division, not three (2-D keeps its bits)
  } else {
    f.n = dx / f.d;
  }
  f.li = 0.5 * (f.d + ri - rj);
  f.lj = f.d - f.li;
  Vec<D> vrel;
  if constexpr (D == 3) {
    // w_j x (-l_j n) - w_i x (l_i n) = n x (l_i w_i + l_j w_j): one cross product.
    vrel = (vj - vi) + f.n.cross(f.li * wi + f.lj * wj);
  } else {
    vrel = (vj + cross(wj, Vec<D>(-f.lj * f.n))) - (vi + cross(wi, Vec<D>(f.li * f.n)));
  }
  f.vn = vrel.dot(f.n);
  f.vt = vrel - f.vn * f.n;
  return f;
}

// The element-spring in 2-D, in the pair's own frame (n from i to j, t = perp(n)):
// `overlap`, the normal relative velocity `vn` (> 0 separating) and the tangential one
// `vt`; `ft` is the tangential spring's history (signed, along t; force on i), updated in
// place. Returns the force on i as its normal part (compression positive) and tangential
// part, and the dashpots' shares of both (their work is booked by the integrator). Adds
// stored energy and slip dissipation to `elastic` and `dissipated`.
struct ElementSpring2D {
  double fn, ft;                // force on i = -fn n + ft t
  double dashpot_n, dashpot_t;  // dashpots' share: on i = dashpot_n n + dashpot_t t
};

// The law in general form, for both dashpot schemes (Scene::DashpotScheme):
// - the dashpots act on (vn_dash, vt_dash), weighted by `weight`, the fraction of the
//   step's time cell [t - dt/2, t + dt/2] the pair is in contact;
// - the tangential spring grows by k_es dt vt_spring, weighted by `increment`, the
//   fraction of the step [t - dt, t] the pair was in contact.
// The half-step scheme passes the half-step velocities and weights of 1; the second-order
// scheme, velocities predicted at the full step and the contact's onset and end resolved
// within the step (a dashpot switches on and off with its contact: sampled whole, that
// jump is an O(dt) impulse error, and so is a first increment counted from before the
// contact began).
inline ElementSpring2D element_spring_2d(const ContactLaw& law, double overlap, double vn_dash,
                                         double vt_dash, double weight, double vt_spring,
                                         double increment, double dt, double& ft, double& elastic,
                                         double& dissipated) {
  // Normal: compression positive. The dashpot acts for as long as the elements overlap,
  // which gives the exact linear-oscillator contact time and restitution.
  ElementSpring2D out;
  out.dashpot_n = weight * law.eta_n * vn_dash;
  out.fn = law.kn * overlap - out.dashpot_n;
  elastic += 0.5 * law.kn * overlap * overlap;
  const double limit = law.mu * std::max(out.fn, 0.0);
  const double before = ft;  // the history this step starts from
  ft += law.ks * dt * increment * vt_spring;
  if (std::abs(ft) > limit) {
    // Slip: the slider holds the spring at the Coulomb limit; no dashpot while sliding.
    // It dissipates the work put into the tangential spring over the step (by the
    // trapezoid rule, as the integrator applies it) less the change of its stored
    // energy: (F_cap + F_before) (F_trial - F_cap) / (2 k_es); zero while sticking.
    const double capped = std::copysign(limit, ft);
    dissipated += 0.5 * (capped + before) * (ft - capped) * law.inv_ks;
    ft = capped;
    out.ft = ft;
    out.dashpot_t = 0;
  } else {
    out.dashpot_t = weight * law.eta_s * vt_dash;
    out.ft = ft + out.dashpot_t;
  }
  elastic += 0.5 * ft * ft * law.inv_ks;
  return out;
}

// The half-step scheme: one velocity for both, whole steps.
inline ElementSpring2D element_spring_2d(const ContactLaw& law, double overlap, double vn,
                                         double vt, double dt, double& ft, double& elastic,
                                         double& dissipated) {
  return element_spring_2d(law, overlap, vn, vt, 1.0, vt, 1.0, dt, ft, elastic, dissipated);
}

// Where a contact's onset or end falls within a step, from the overlap now (`overlap`,
// negative for a gap) and the normal relative velocity (> 0 separating), the overlap
// taken as linear in time: the fraction of the time cell [t - dt/2, t + dt/2] in contact
// (the dashpots' weight; velocity at the full step), and of the step [t - dt, t] (the
// tangential spring's first increment; half-step velocity).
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

// The same law on a PairFrame, as vectors (walls, tests, and the 3-D form). `ft` is the
// history: signed along t in 2-D, a vector kept in the tangent plane in 3-D.
template <int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(const ContactLaw& law, double overlap,
                                                          const PairFrame<D>& f, double dt,
                                                          Tangent<D>& ft, double& elastic,
                                                          double& dissipated, Vec<D>& dashpot) {
  return element_spring_force<D>(law, overlap, f, f, ContactFractions{}, dt, ft, elastic,
                                 dissipated, dashpot);
}
// The general form: the tangential spring grows with `f`'s (half-step) velocity, the
// dashpots act on `dash`'s, with the contact fractions `c` (see element_spring_2d).
template <int D>
[[gnu::always_inline]] inline Vec<D> element_spring_force(const ContactLaw& law, double overlap,
                                                          const PairFrame<D>& f,
                                                          const PairFrame<D>& dash,
                                                          ContactFractions c, double dt,
                                                          Tangent<D>& ft, double& elastic,
                                                          double& dissipated, Vec<D>& dashpot) {
  if constexpr (D == 2) {
    const Vec<D> t(-f.n.y(), f.n.x());
    const auto e = element_spring_2d(law, std::max(overlap, 0.0), dash.vn, dash.vt.dot(t), c.cell,
                                     f.vt.dot(t), c.step, dt, ft, elastic, dissipated);
    dashpot = e.dashpot_n * f.n + e.dashpot_t * t;
    return -e.fn * f.n + e.ft * t;
  } else {
    const double fn = law.kn * overlap - law.eta_n * f.vn;
    elastic += 0.5 * law.kn * overlap * overlap;
    dashpot = law.eta_n * f.vn * f.n;
    const double limit = law.mu * std::max(fn, 0.0);
    ft = rotate_into_tangent_plane(ft, f.n);
    const Vec<D> before = ft;
    ft += law.ks * dt * f.vt;
    const double ft_norm2 = ft.squaredNorm();
    Vec<D> tangential;
    if (ft_norm2 > limit * limit) {
      const double ft_norm = std::sqrt(ft_norm2);
      const Vec<D> capped = ft_norm > 0 ? Vec<D>(ft * (limit / ft_norm)) : Vec<D>::Zero();
      dissipated += 0.5 * (capped + before).dot(ft - capped) * law.inv_ks;
      ft = capped;
      tangential = ft;
    } else {
      tangential = ft + law.eta_s * f.vt;
      dashpot += law.eta_s * f.vt;
    }
    elastic += 0.5 * ft.squaredNorm() * law.inv_ks;
    return -fn * f.n + tangential;
  }
}

}  // namespace edem
