// Generators that expand a scene's shapes into elements. Each returns elements in a
// fixed order, so the same scene gives the same model.
#pragma once

#include <vector>

#include "edem/scene.hpp"

namespace edem {

// A template for the elements a generator makes: everything but position and id.
struct ElementTemplate {
  double r = 0;
  int material = 0;
  int group = -1;
  int cde = -1;
  bool wall = false;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  SourceMark mark;
};

// nx x ny circles; square rows, or hexagonal rows (odd rows shifted by half a spacing,
// rows sqrt(3)/2 spacing apart), from the centre of the first circle at `origin`.
std::vector<ElementSpec<2>> rectangle_lattice(const Eigen::Vector2d& origin, int nx, int ny,
                                              double spacing, bool hexagonal,
                                              const ElementTemplate& t, std::int64_t first_id);

// Evenly spaced circles on the segment from `a` to `b` (both ends included), at most
// `spacing` apart.
std::vector<ElementSpec<2>> element_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                         double spacing, const ElementTemplate& t,
                                         std::int64_t first_id);

}  // namespace edem
