#include "edem/builders.hpp"

#include <cmath>

namespace edem {

namespace {
ElementSpec<2> make(const ElementTemplate& t, const Eigen::Vector2d& x, std::int64_t id) {
  ElementSpec<2> e;
  e.id = id;
  e.x = x;
  e.v = t.v;
  e.r = t.r;
  e.material = t.material;
  e.group = t.group;
  e.cde = t.cde;
  e.wall = t.wall;
  e.mark = t.mark;
  return e;
}
}  // namespace

std::vector<ElementSpec<2>> rectangle_lattice(const Eigen::Vector2d& origin, int nx, int ny,
                                              double spacing, bool hexagonal,
                                              const ElementTemplate& t, std::int64_t first_id) {
  std::vector<ElementSpec<2>> out;
  out.reserve(static_cast<std::size_t>(nx) * ny);
  const double dy = hexagonal ? spacing * std::sqrt(3.0) / 2 : spacing;
  for (int row = 0; row < ny; ++row) {
    const double shift = hexagonal && (row % 2 == 1) ? 0.5 * spacing : 0.0;
    for (int col = 0; col < nx; ++col)
      out.push_back(make(t, origin + Eigen::Vector2d(col * spacing + shift, row * dy),
                         first_id + static_cast<std::int64_t>(out.size())));
  }
  return out;
}

std::vector<ElementSpec<2>> element_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                         double spacing, const ElementTemplate& t,
                                         std::int64_t first_id) {
  const double length = (b - a).norm();
  const int gaps = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  std::vector<ElementSpec<2>> out;
  for (int k = 0; k <= gaps; ++k)
    out.push_back(make(t, a + (b - a) * (static_cast<double>(k) / gaps), first_id + k));
  return out;
}

}  // namespace edem
