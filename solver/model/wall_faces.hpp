// Where a moving wall's face is, and the boxes and lengths the laboratory takes from the
// faces: the scene reader checks them at set-up, the engine follows them as walls move.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "model/laboratory.hpp"
#include "model/scene.hpp"

namespace edem {

// A moving wall's face at the start, as the signed offset s along its direction d: the
// sample lies where x . d >= s. A planar wall's face is its plane (its first point); a
// group's, the surface of its members nearest the sample, max over members of x . d + r.
template <int D>
double face_at_start(const Scene<D>& scene, const MovingWall<D>& w) {
  if (w.planar_wall >= 0) return scene.planar_walls[w.planar_wall].a.dot(w.direction);
  double s = -std::numeric_limits<double>::infinity();
  for (const auto& e : scene.elements)
    if (e.group == w.group) s = std::max(s, e.x.dot(w.direction) + e.r);
  return s;
}

// The distance between two opposite walls' faces, a's at s_a, b's at s_b (their
// directions opposite): the sample spans s_a <= x . d_a <= -s_b.
inline double face_distance(double s_a, double s_b) { return -(s_a + s_b); }

// The box between a measurement region's walls, from their faces `s` (indexed by moving
// wall): each wall bounds the coordinate its direction is along.
template <int D>
void box_between(const std::vector<MovingWall<D>>& walls, const std::vector<int>& region,
                 const std::vector<double>& s, Vec<D>& lo, Vec<D>& hi) {
  for (int w : region) {
    const auto& d = walls[w].direction;
    for (int k = 0; k < D; ++k) {
      if (d[k] > 0.5) lo[k] = s[w];
      if (d[k] < -0.5) hi[k] = -s[w];
    }
  }
}

// A wall's area (2-D: per metre of thickness) from the faces `s`: given, or the product
// of its span's face distances.
template <int D>
double wall_area(const std::vector<MovingWall<D>>& walls, int w, const std::vector<double>& s) {
  const auto& m = walls[w];
  if (m.span.empty()) return m.area;
  double a = 1;
  for (const auto& p : m.span) a *= face_distance(s[p[0]], s[p[1]]);
  return a;
}

}  // namespace edem
