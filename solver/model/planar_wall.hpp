// Contact of an element with a planar wall: the exact, cheap ground for a flat floor or
// slope. The wall is a rigid body, at rest or translating at its velocity (moving_walls);
// the element-spring is the same law as between elements, with the normal from the
// wall's nearest point to the element's centre and the velocity relative to the wall.
#pragma once

#include <algorithm>
#include <optional>

#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem {

// The point of triangle abc nearest to p, by the region of p among the triangle's
// vertices, edges and face (Ericson, Real-Time Collision Detection, sec. 5.1.5).
template <int D>
inline Vec<D> nearest_on_triangle(const Vec<D>& a, const Vec<D>& b, const Vec<D>& c,
                                  const Vec<D>& p) {
  const Vec<D> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec<D> bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec<D> cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The signed distance of x from a plane wall's plane (negative behind it).
template <int D>
inline double plane_distance(const PlanarWall<D>& w, const Vec<D>& x) {
  return (x - w.a).dot(w.normal);
}

// Nearest point of the wall to x, and whether x is on the wall's active side.
template <int D>
inline Vec<D> nearest_point(const PlanarWall<D>& w, const Vec<D>& x) {
  using Kind = typename PlanarWall<D>::Kind;
  if (w.kind == Kind::Plane) return x - plane_distance(w, x) * w.normal;
  if (w.kind == Kind::Rectangle) {
    // Perpendicular edges: the clamped coordinates along each are the nearest point.
    const Vec<D> d = x - w.a;
    return w.a + std::clamp(d.dot(w.b) / w.b.squaredNorm(), 0.0, 1.0) * w.b +
           std::clamp(d.dot(w.c) / w.c.squaredNorm(), 0.0, 1.0) * w.c;
  }
  if (w.kind == Kind::Triangle) return nearest_on_triangle<D>(w.a, w.b, w.c, x);
  const Vec<D> ab = w.b - w.a;
  const double t = std::clamp((x - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return w.a + t * ab;
}

// The distance of a centre x from the wall: signed for a plane (negative behind it: the
// element is pushed out), to the nearest point for the other kinds.
template <int D>
inline double wall_distance(const PlanarWall<D>& w, const Vec<D>& x) {
  if (w.kind == PlanarWall<D>::Kind::Plane) return plane_distance(w, x);
  return (x - nearest_point(w, x)).norm();
}

// The pair frame of an element touching a wall, with the element as "j" so that the
// normal points from the wall into the element, and the overlap; nullopt when apart by
// `gap` or more (a gap of 0: when not touching).
template <int D>
inline std::optional<std::pair<PairFrame<D>, double>> wall_frame(const PlanarWall<D>& w,
                                                                 const Vec<D>& x, const Vec<D>& v,
                                                                 const Spin<D>& omega, double r,
                                                                 double gap = 0) {
  const Vec<D> c = nearest_point(w, x);
  Vec<D> n;
  double d;
  if (w.kind == PlanarWall<D>::Kind::Plane) {
    d = plane_distance(w, x);  // signed: an element behind the plane is pushed out
    n = w.normal;
  } else {
    d = (x - c).norm();
    if (d == 0) return std::nullopt;
    n = (x - c) / d;
  }
  const double overlap = r - d;
  if (overlap <= -gap) return std::nullopt;
  PairFrame<D> f;
  f.n = n;
  f.d = d;
  f.lj = r - 0.5 * overlap;  // common point midway into the overlap
  f.li = 0;
  const Vec<D> vrel = v - w.velocity + cross(omega, Vec<D>(-f.lj * n));
  f.vn = vrel.dot(n);
  f.vt = vrel - f.vn * n;
  return std::make_pair(f, overlap);
}

}  // namespace edem
