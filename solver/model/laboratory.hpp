// The virtual laboratory's scene data: walls that move (a planar wall, or a group of wall
// elements, driven at a velocity, by a table of velocities, or by a servo to a target
// stress) and what a run measures of the medium (the Love-Weber stress, porosity,
// coordination, fabric, strains from the walls). Plain data; the engine's walls.hpp moves
// them and analysis/laboratory.hpp measures.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/geometry.hpp"

namespace edem {

// A moving wall. It moves along `direction` only, the unit vector pointing from the wall
// into the sample: a positive velocity advances it into the sample, and its stress is the
// sample's push against it along -direction over its area (compression positive).
template <int D>
struct MovingWall {
  std::string name;
  int planar_wall = -1;  // an index into Scene::planar_walls, or ...
  int group = -1;        // ... a group of wall elements, moved as one rigid body
  Vec<D> direction = Vec<D>::Zero();
  enum class Drive { Velocity, Table, Servo };
  Drive drive = Drive::Velocity;
  double velocity = 0;                           // Drive::Velocity, m/s
  std::vector<std::pair<double, double>> table;  // Drive::Table: (t, v), linear between
  double stress = 0;                             // Drive::Servo: target, Pa (2-D: N/m)
  double gain_factor = 0.5;                      // servo: G = factor A / (k_c dt) ...
  double gain = 0;                               // ... or a fixed G, m/(s Pa) (0: factor)
  double max_speed = 0;                          // servo: |v| at most this, m/s
  // The wall's area (2-D: length, per metre of thickness): given, or the product of the
  // distances between the pairs of moving walls in `span` (one pair in 2-D, two in 3-D),
  // which follows the sample as it deforms.
  double area = 0;
  std::vector<std::array<int, 2>> span;
  SourceMark mark;

  // The prescribed velocity at time t (Drive::Velocity and Drive::Table): a table is
  // linear between its points and held at its ends.
  double velocity_at(double t) const {
    if (drive == Drive::Velocity) return velocity;
    if (table.empty()) return 0;
    if (t <= table.front().first) return table.front().second;
    if (t >= table.back().first) return table.back().second;
    const auto hi = std::upper_bound(table.begin(), table.end(), t,
                                     [](double a, const auto& p) { return a < p.first; });
    const auto lo = hi - 1;
    const double s = (t - lo->first) / (hi->first - lo->first);
    return lo->second + s * (hi->second - lo->second);
  }
};

// What a run measures of the medium each series sample (scene key `measure`). The
// region is the box between four (2-D) or six (3-D) moving walls whose directions are
// the coordinate axes, following them as they move, or a fixed box. The quantities are
// over the mobile elements whose centres lie in it.
template <int D>
struct Measurement {
  bool on = false;
  std::vector<int> walls;  // the region's walls (moving-wall indices); empty: the box
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
  // Strains from pairs of opposite moving walls: (name, wall a, wall b), the change of
  // their distance over its start, compression positive.
  struct Strain {
    std::string name;
    int a = -1, b = -1;
  };
  std::vector<Strain> strains;
  SourceMark mark;
};

}  // namespace edem
