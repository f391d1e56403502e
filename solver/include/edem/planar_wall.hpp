// Contact of an element with a planar wall: the exact, cheap ground for a flat floor or
// slope. The wall is a body at rest; the element-spring is the same law as between
// elements, with the normal from the wall's nearest point to the element's centre.
#pragma once

#include <optional>

#include "edem/element_spring.hpp"
#include "edem/scene.hpp"

namespace edem {

// Nearest point of the wall to x, and whether x is on the wall's active side.
template <int D>
inline Vec<D> nearest_point(const PlanarWall<D>& w, const Vec<D>& x) {
  if (w.kind == PlanarWall<D>::Kind::Plane) return x - (x - w.a).dot(w.normal) * w.normal;
  const Vec<D> ab = w.b - w.a;
  const double t = std::clamp((x - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return w.a + t * ab;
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
    d = (x - w.a).dot(w.normal);  // signed: an element behind the plane is pushed out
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
  const Vec<D> vrel = v + cross(omega, Vec<D>(-f.lj * n));
  f.vn = vrel.dot(n);
  f.vt = vrel - f.vn * n;
  return std::make_pair(f, overlap);
}

}  // namespace edem
