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
#include "core/lanes.hpp"
#include "model/laws/bond/breaks.hpp"
#include "model/laws/bond/pore_spring.hpp"
#include "model/scene.hpp"

namespace edem {

namespace law {

// A quaternion in number type T (Eigen's order of coefficients: x, y, z, w).
template <class T>
struct Quat {
  T x, y, z, w;
};
inline Quat<double> quat(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
template <class T>
[[gnu::always_inline]] inline Quat<T> conjugate(const Quat<T>& q) {
  return {-q.x, -q.y, -q.z, q.w};
}
// The product a b, in the order of Eigen's SSE2 kernel for doubles (Geometry_SIMD.h:
// pairs (x, y) and (z, w), each a sum of two products' sums), so that the double instance
// gives Eigen's bits (test SphereBonds.QuaternionProductIsEigens).
template <class T>
[[gnu::always_inline]] inline Quat<T> product(const Quat<T>& a, const Quat<T>& b) {
  return {(a.w * b.x + a.y * b.z) - (a.z * b.y - a.x * b.w),
          (a.w * b.y + a.y * b.w) + (a.z * b.x - a.x * b.z),
          (a.w * b.z - a.y * b.x) + (a.z * b.w + a.x * b.y),
          (a.w * b.w - a.y * b.y) - (a.z * b.z + a.x * b.x)};
}
// e1 of a frame q: the first column of a unit quaternion's rotation matrix, without the
// two cross products of a general q v q*.
template <class T>
[[gnu::always_inline]] inline V<T, 3> first_axis(const Quat<T>& q) {
  return V<T, 3>(T(1.0) - T(2.0) * (q.y * q.y + q.z * q.z), T(2.0) * (q.x * q.y + q.w * q.z),
                 T(2.0) * (q.x * q.z - q.w * q.y));
}

// A spring's rest geometry (PoreSpring<3>), in number type T.
template <class T>
struct SphereBondRest {
  T d0, li0, k_pb, k_pt;
  Quat<T> frame_i, frame_j;
};
inline SphereBondRest<double> sphere_bond_rest(const PoreSpring<3>& s) {
  return {s.d0, s.li0, s.k_pb, s.k_pt, quat(s.frame_i), quat(s.frame_j)};
}

// The springs of a bond between spheres at offset dx = x_j - x_i, the elements turned
// to q_i and q_j (the header's comment has the law): the line, the deformation, the shear
// spring's force across the line, what the springs put on the pair (force on i, moments
// on i and j), the stored energy, F_n (compression positive) and |F_s|^2 of the springs.
// The short kernel (the scalar and the vector bond loops) runs it for undamped springs
// clear of both break criteria, the reference law (sphere_bond_load) for every spring.
template <class T>
struct SphereBondSprings {
  V<T, 3> n;
  T d, stretch;
  V<T, 3> u, shear;  // shear displacement (m), and the shear spring's force across n
  V<T, 3> on_i, moment_i, moment_j;
  T elastic, fn, fs2;
};
template <class T>
[[gnu::always_inline]] inline SphereBondSprings<T> sphere_bond_springs(const BondCoef<T>& c,
                                                                       const SphereBondRest<T>& s,
                                                                       const V<T, 3>& dx,
                                                                       const Quat<T>& qi,
                                                                       const Quat<T>& qj) {
  using V3 = V<T, 3>;
  SphereBondSprings<T> f;
  f.d = sqrt(dot(dx, dx));
  const T inv_d = T(1.0) / f.d;  // one division for n and the shear's d0 / d
  f.n = dx * inv_d;
  f.stretch = f.d - s.d0;
  // The two copies of the bond's frame, and the rotation r = (w, v) from i's to j's.
  const Quat<T> fi = product(qi, s.frame_i), fj = product(qj, s.frame_j);
  const Quat<T> r = product(fj, conjugate(fi));
  const V3 e1i = first_axis(fi), e1j = first_axis(fj);
  const V3 v(r.x, r.y, r.z);
  const T lj0 = s.d0 - s.li0;
  f.u = s.d0 * f.n - s.li0 * e1i - lj0 * e1j;
  const V3 ut = f.u - dot(f.u, f.n) * f.n;
  f.shear = (c.k_ps * s.d0 * inv_d) * ut;
  f.on_i = c.k_pn * f.stretch * f.n + f.shear;
  // For a relative rotation by a about the unit axis u, the frames' axes a_k, b_k = R a_k
  // give sum_k a_k x b_k = 2 sin(a) u = 4 w v, so the twisting moment's
  // e2^i x e2^j + e3^i x e3^j is 4 w v - e1^i x e1^j; and the twisting measure
  // 2 (1 - cos a) c^2 is 4 (v . e1)^2.
  const V3 bend = cross(e1i, e1j);
  const V3 rotational = (s.k_pb - s.k_pt) * bend + T(2.0) * s.k_pt * r.w * v;
  f.moment_i = c.k_ps * s.li0 * cross(e1i, f.u) + rotational;
  f.moment_j = c.k_ps * lj0 * cross(e1j, f.u) - rotational;
  const T twist = dot(v, e1i);
  f.elastic = T(0.5) * c.k_pn * f.stretch * f.stretch + T(0.5) * c.k_ps * squared_norm(f.u) +
              T(0.5) * s.k_pb * squared_norm(V3(e1j - e1i)) + T(2.0) * s.k_pt * twist * twist;
  f.fn = -c.k_pn * f.stretch;
  f.fs2 = squared_norm(f.shear);
  return f;
}
// Whether the short kernel may take it: within beta and inside the Coulomb line (on the
// springs' own forces, as an undamped bond has no other) by the margin; false for NaNs.
template <class T>
[[gnu::always_inline]] inline Mask<T> sphere_bond_clear(const BondCoef<T>& c, const T& d0,
                                                        const SphereBondSprings<T>& f) {
  constexpr double m2 = (1 + kBreakScreen) * (1 + kBreakScreen);
  const T line = coulomb_line(c.cohesion, c.mu, f.fn);
  return f.d <= c.beta * d0 && line > T(0.0) && f.fs2 * T(m2) < line * line;
}

}  // namespace law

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

// The reference law: the springs (law::sphere_bond_springs on doubles) and the dashpots.
[[gnu::always_inline]] inline SphereBondLoad sphere_bond_load(
    const PoreSpringSet& p, const PoreSpring<3>& s, const Eigen::Vector3d& xi,
    const Eigen::Vector3d& xj, const Eigen::Quaterniond& qi, const Eigen::Quaterniond& qj,
    const Eigen::Vector3d& vi, const Eigen::Vector3d& vj, const Eigen::Vector3d& wi,
    const Eigen::Vector3d& wj) {
  using V3 = Eigen::Vector3d;
  SphereBondLoad l;
  const auto f = law::sphere_bond_springs<double>(law::bond_coef(p), law::sphere_bond_rest(s),
                                                  xj - xi, law::quat(qi), law::quat(qj));
  l.n = f.n, l.d = f.d, l.stretch = f.stretch, l.u = f.u;
  l.force_on_i = f.on_i, l.moment_i = f.moment_i, l.moment_j = f.moment_j;
  l.elastic = f.elastic;
  l.fn = f.fn;
  if (!p.damped()) {
    l.dashpot_on_i = l.dashpot_moment_i = l.dashpot_lever_i = l.dashpot_lever_j = V3::Zero();
    l.fs2 = f.fs2;
    return l;
  }
  // Dashpots at the common point c, li0 d / d0 from i along n (lj0 d / d0 from j).
  const double li0 = s.li0, lj0 = s.lj0();
  l.dashpot_lever_i = li0 * (l.d / s.d0) * l.n;
  l.dashpot_lever_j = -lj0 * (l.d / s.d0) * l.n;
  const V3 vrel = (vj + wj.cross(l.dashpot_lever_j)) - (vi + wi.cross(l.dashpot_lever_i));
  const double vn = vrel.dot(l.n);
  const V3 vt = vrel - vn * l.n;
  l.dashpot_on_i = p.eta_pn * vn * l.n + p.eta_ps * vt;
  l.dashpot_moment_i = p.eta_pr * (wj - wi);
  l.fn -= p.eta_pn * vn;
  l.fs2 = (f.shear + p.eta_ps * vt).squaredNorm();
  return l;
}

// Which criterion, if any, breaks the bond in the state l (beta first, then Coulomb).
inline std::optional<BreakMode> sphere_bond_break(const PoreSpringSet& p, const PoreSpring<3>& s,
                                                  const SphereBondLoad& l) {
  if (l.d > p.beta * s.d0) return BreakMode::Tension;
  // |F_s| > line, without the square root: always past a negative line (the apex).
  return coulomb_break(coulomb_line(p.cohesion, p.mu, l.fn),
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
