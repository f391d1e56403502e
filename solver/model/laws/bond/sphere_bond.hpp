// The pore-spring between spheres (3-D): normal, shear, bending and twisting parts, all
// in total form from one stored energy, so that its forces and moments are exact
// derivatives (an undamped CDE of spheres does not drift) and a rigid motion of the pair
// loads nothing. The 2-D law (pore_spring.hpp) is its planar case to first order.
//
// Each element carries a copy of the bond's frame (e1, e2, e3), e1 along the line of
// centres when the bond was made (PoreSpring<3>). Now, with n the line of centres and
// e_k^i, e_k^j the two copies:
//   normal    s = d - d0,
//   shear     u = d0 n - li0 e1^i - lj0 e1^j (the common point's displacement relative
//             to each element: li0 (n - e1^i) + lj0 (n - e1^j); to first order the 2-D
//             li0 (turn - turn_i) + lj0 (turn - turn_j) along the tangent),
//   bending   |e1^j - e1^i|^2 = 2 (1 - cos a) (1 - c^2),
//   twisting  (|e2^j - e2^i|^2 + |e3^j - e3^i|^2 - |e1^j - e1^i|^2) / 2 = 2 (1 - cos a) c^2,
// for a relative rotation of angle a about an axis at cos^-1 c to e1: the split into
// bending and twisting does not depend on the order of rotations (like Wang's
// decomposition, which LAMMPS BPM and ESyS-Particle use), and to second order
//   U = k_pn s^2 / 2 + k_ps |u|^2 / 2 + k_pb |bend|^2 / 2 + k_pt twist^2 / 2.
// Forces and moments, its derivatives (a turn dphi of element i moves e^i by dphi x e^i):
//   on i: k_pn s n + k_ps (d0 / d) (u - (u.n) n), on j its opposite;
//   moment on i: k_ps li0 e1^i x u + k_pb e1^i x e1^j
//                + k_pt / 2 (e2^i x e2^j + e3^i x e3^j - e1^i x e1^j),
//   on j: k_ps lj0 e1^j x u minus the rotational part.
// Dashpots: eta_pn vn along n and eta_ps vt at the common point (li0 d / d0 from i, so
// that the pair's forces meet there and balance their moments), and eta_pr (w_j - w_i)
// on i. A bond breaks as in 2-D: d / d0 > beta (tension), or |F_s| > C + mu F_n
// (shear; apex where the line has passed its apex in tension).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <utility>

#include "core/geometry.hpp"
#include "model/laws/bond/breaks.hpp"
#include "model/laws/bond/pore_spring.hpp"
#include "model/scene.hpp"

namespace edem {

struct SphereBondLoad {
  Eigen::Vector3d n;  // line of centres, i to j
  double d = 0, stretch = 0;
  Eigen::Vector3d u;                                 // shear displacement, m
  Eigen::Vector3d force_on_i, moment_i, moment_j;    // the springs
  Eigen::Vector3d dashpot_on_i, dashpot_moment_i;    // the dashpots (-dashpot_moment_i on j,
  Eigen::Vector3d dashpot_lever_i, dashpot_lever_j;  // with the force at these offsets)
  double fn = 0;   // normal force, compression positive, springs and dashpot, N
  double fs2 = 0;  // tangential force magnitude squared, springs and dashpot, N^2
  double fs() const { return std::sqrt(fs2); }
  double elastic = 0;  // stored energy, J
};

[[gnu::always_inline]] inline SphereBondLoad sphere_bond_load(
    const PoreSpringSet& p, const PoreSpring<3>& s, const Eigen::Vector3d& xi,
    const Eigen::Vector3d& xj, const Eigen::Quaterniond& qi, const Eigen::Quaterniond& qj,
    const Eigen::Vector3d& vi, const Eigen::Vector3d& vj, const Eigen::Vector3d& wi,
    const Eigen::Vector3d& wj) {
  using V3 = Eigen::Vector3d;
  SphereBondLoad l;
  const V3 dx = xj - xi;
  l.d = dx.norm();
  const double inv_d = 1 / l.d;  // one division for n and the shear's d0 / d
  l.n = dx * inv_d;
  l.stretch = l.d - s.d0;
  // The two copies of the bond's frame, and the rotation r = (w, v) from i's to j's.
  const Eigen::Quaterniond fi = qi * s.frame_i, fj = qj * s.frame_j;
  const Eigen::Quaterniond r = fj * fi.conjugate();
  // e1 of each copy: the first column of its rotation matrix (a unit quaternion's),
  // without the two cross products of a general q v q*.
  auto first_axis = [](const Eigen::Quaterniond& q) {
    const double x = q.x(), y = q.y(), z = q.z(), w = q.w();
    return V3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y));
  };
  const V3 e1i = first_axis(fi), e1j = first_axis(fj);
  const V3 v = r.vec();
  const double li0 = s.li0, lj0 = s.lj0();
  l.u = s.d0 * l.n - li0 * e1i - lj0 * e1j;
  const V3 ut = l.u - l.u.dot(l.n) * l.n;
  const V3 shear = (p.k_ps * s.d0 * inv_d) * ut;
  l.force_on_i = p.k_pn * l.stretch * l.n + shear;
  // For a relative rotation by a about the unit axis u, the frames' axes a_k, b_k = R a_k
  // give sum_k a_k x b_k = 2 sin(a) u = 4 w v, so the twisting moment's
  // e2^i x e2^j + e3^i x e3^j is 4 w v - e1^i x e1^j; and the twisting measure
  // 2 (1 - cos a) c^2 is 4 (v . e1)^2.
  const V3 bend = e1i.cross(e1j);
  const V3 rotational = (s.k_pb - s.k_pt) * bend + 2 * s.k_pt * r.w() * v;
  l.moment_i = p.k_ps * li0 * e1i.cross(l.u) + rotational;
  l.moment_j = p.k_ps * lj0 * e1j.cross(l.u) - rotational;
  const double twist = v.dot(e1i);
  l.elastic = 0.5 * p.k_pn * l.stretch * l.stretch + 0.5 * p.k_ps * l.u.squaredNorm() +
              0.5 * s.k_pb * (e1j - e1i).squaredNorm() + 2 * s.k_pt * twist * twist;
  l.fn = -p.k_pn * l.stretch;
  if (!p.damped()) {
    l.dashpot_on_i = l.dashpot_moment_i = l.dashpot_lever_i = l.dashpot_lever_j = V3::Zero();
    l.fs2 = shear.squaredNorm();
    return l;
  }
  // Dashpots at the common point c, li0 d / d0 from i along n (lj0 d / d0 from j).
  l.dashpot_lever_i = li0 * (l.d / s.d0) * l.n;
  l.dashpot_lever_j = -lj0 * (l.d / s.d0) * l.n;
  const V3 vrel = (vj + wj.cross(l.dashpot_lever_j)) - (vi + wi.cross(l.dashpot_lever_i));
  const double vn = vrel.dot(l.n);
  const V3 vt = vrel - vn * l.n;
  l.dashpot_on_i = p.eta_pn * vn * l.n + p.eta_ps * vt;
  l.dashpot_moment_i = p.eta_pr * (wj - wi);
  l.fn -= p.eta_pn * vn;
  l.fs2 = (shear + p.eta_ps * vt).squaredNorm();
  return l;
}

// Which criterion, if any, breaks the bond in the state l (beta first, then Coulomb).
inline std::optional<BreakMode> sphere_bond_break(const PoreSpringSet& p, const PoreSpring<3>& s,
                                                  const SphereBondLoad& l) {
  if (l.d > p.beta * s.d0) return BreakMode::Tension;
  // |F_s| > line, without the square root: always past a negative line (the apex).
  return coulomb_break(p.cohesion + p.mu * l.fn,
                       [&](double line) { return line < 0 || l.fs2 > line * line; });
}

// What a bond that breaks at this step releases: its stored energy, booked as dissipated
// by fracture. As in 2-D (pore_spring_evaluate), the spring carried its previous force
// through half of this step, so what it releases is the mean of the energy it stored
// before the step (the pair moved back by its half-step velocities and spins) and now.
inline double sphere_bond_released(const PoreSpringSet& p, const PoreSpring<3>& s,
                                   const SphereBondLoad& now, const Eigen::Vector3d& xi,
                                   const Eigen::Vector3d& xj, const Eigen::Quaterniond& qi,
                                   const Eigen::Quaterniond& qj, const Eigen::Vector3d& vi,
                                   const Eigen::Vector3d& vj, const Eigen::Vector3d& wi,
                                   const Eigen::Vector3d& wj, double dt) {
  Eigen::Quaterniond qi0 = qi, qj0 = qj;
  advance_rotation(qi0, wi, -dt);
  advance_rotation(qj0, wj, -dt);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const double before =
      sphere_bond_load(p, s, xi - dt * vi, xj - dt * vj, qi0, qj0, zero, zero, zero, zero).elastic;
  return 0.5 * (before + now.elastic);
}

// The dashpots' moments on i and j: their force acts at the common point (the levers),
// and eta_pr (w_j - w_i) on i, its opposite on j.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> sphere_bond_dashpot_moments(
    const SphereBondLoad& l) {
  return {l.dashpot_lever_i.cross(l.dashpot_on_i) + l.dashpot_moment_i,
          l.dashpot_lever_j.cross(Eigen::Vector3d(-l.dashpot_on_i)) - l.dashpot_moment_i};
}

}  // namespace edem
