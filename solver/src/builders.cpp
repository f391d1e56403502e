#include "edem/builders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

namespace edem {

std::vector<ElementSpec<2>> hollow_square(const Eigen::Vector2d& origin, int n, double spacing,
                                          const ElementTemplate& t, std::int64_t first_id) {
  std::vector<ElementSpec<2>> out;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col)
      if (row == 0 || row == n - 1 || col == 0 || col == n - 1)
        out.push_back(make(t, origin + spacing * Eigen::Vector2d(col, row),
                           first_id + static_cast<std::int64_t>(out.size())));
  return out;
}

namespace {

bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    const auto &pa = poly[a], &pb = poly[b];
    if ((pa.y() > p.y()) != (pb.y() > p.y()) &&
        p.x() < (pb.x() - pa.x()) * (p.y() - pa.y()) / (pb.y() - pa.y()) + pa.x())
      in = !in;
  }
  return in;
}

double distance_to_boundary(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    const Eigen::Vector2d ab = poly[a] - poly[b];
    const double s = std::clamp((p - poly[b]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (poly[b] + s * ab)).norm());
  }
  return best;
}

// Deterministic generator: splitmix64, so that a seed means the same model everywhere.
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

}  // namespace

std::vector<ElementSpec<2>> polygon_fill(const std::vector<Eigen::Vector2d>& polygon,
                                         const std::vector<double>& radii, double bond_reach,
                                         const ElementTemplate& t, std::int64_t first_id) {
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const auto& v : polygon) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  std::vector<ElementSpec<2>> out;
  auto fits = [&](const Eigen::Vector2d& x, double r) {
    if (!inside_polygon(polygon, x) || distance_to_boundary(polygon, x) < r * (1 - 1e-9))
      return false;
    for (const auto& e : out)
      if ((e.x - x).norm() < (e.r + r) * (1 - 1e-9)) return false;
    return true;
  };
  auto touches = [&](const Eigen::Vector2d& x, double r) {
    for (const auto& e : out)
      if ((e.x - x).norm() <= e.r + r + bond_reach) return true;
    return out.empty();
  };
  for (std::size_t k = 0; k < radii.size(); ++k) {
    ElementTemplate tk = t;
    tk.r = radii[k];
    // The largest radius on a hexagonal lattice of pitch 2r; smaller ones tried on a
    // finer hexagonal grid of pitch r/2.
    const double pitch = k == 0 ? 2 * radii[k] : 0.5 * radii[k];
    const double dy = pitch * std::sqrt(3.0) / 2;
    for (int row = 0; lo.y() + radii[k] + row * dy <= hi.y(); ++row) {
      const double shift = row % 2 ? 0.5 * pitch : 0.0;
      for (int col = 0; lo.x() + radii[k] + shift + col * pitch <= hi.x(); ++col) {
        const Eigen::Vector2d x(lo.x() + radii[k] + shift + col * pitch,
                                lo.y() + radii[k] + row * dy);
        if (fits(x, radii[k]) && (k == 0 || touches(x, radii[k])))
          out.push_back(make(tk, x, first_id + static_cast<std::int64_t>(out.size())));
      }
    }
  }
  return out;
}

std::vector<ElementSpec<2>> block_assembly(const Eigen::Vector2d& origin, int rows, int columns,
                                           const BlockShape& block, double spacing,
                                           double block_gap, bool running_bond,
                                           const ElementTemplate& t, std::int64_t first_id) {
  const bool hollow = block.kind == BlockShape::Kind::HollowSquare;
  const int nx = block.nx, ny = hollow ? block.nx : block.ny;
  // Block pitch: the block's own extent plus one element spacing, so that neighbouring
  // blocks touch (block_gap = 0) like the elements inside a block.
  const double wx = nx * spacing + block_gap, wy = ny * spacing + block_gap;
  std::vector<ElementSpec<2>> out;
  int cde = 0;
  for (int row = 0; row < rows; ++row) {
    // Running bond: odd rows shifted by half a block; their last block would stick out,
    // so they have one block fewer.
    const bool shifted = running_bond && row % 2 == 1;
    const int count = shifted ? columns - 1 : columns;
    for (int col = 0; col < count; ++col) {
      const Eigen::Vector2d at =
          origin + Eigen::Vector2d(col * wx + (shifted ? 0.5 * wx : 0), row * wy);
      ElementTemplate tb = t;
      tb.cde = cde++;
      const std::int64_t id = first_id + static_cast<std::int64_t>(out.size());
      const auto made = hollow ? hollow_square(at, nx, spacing, tb, id)
                               : rectangle_lattice(at, nx, ny, spacing, false, tb, id);
      out.insert(out.end(), made.begin(), made.end());
    }
  }
  return out;
}

std::vector<ElementSpec<2>> irregular_blocks(const Eigen::Vector2d& origin, int nx, int ny,
                                             double spacing, bool hexagonal,
                                             const IrregularPartition& p, const ElementTemplate& t,
                                             std::int64_t first_id) {
  auto out = rectangle_lattice(origin, nx, ny, spacing, hexagonal, t, first_id);
  const int n = static_cast<int>(out.size());
  const int in_cdes = n - p.singles;
  if (p.cdes < 1 || p.min_size < 1 || p.max_size < p.min_size || p.singles < 0 ||
      in_cdes < p.cdes * p.min_size || in_cdes > p.cdes * p.max_size)
    throw std::invalid_argument("cannot split " + std::to_string(n) + " elements into " +
                                std::to_string(p.cdes) + " CDEs of " + std::to_string(p.min_size) +
                                " to " + std::to_string(p.max_size) + " and " +
                                std::to_string(p.singles) + " singles");
  // Lattice neighbours: centres one spacing apart.
  std::vector<std::vector<int>> adj(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((out[i].x - out[j].x).norm() < 1.01 * spacing) adj[i].push_back(j), adj[j].push_back(i);

  SplitMix rng{p.seed};
  for (int attempt = 0; attempt < 1000; ++attempt) {
    // Sizes: start at the minimum, hand out the rest one at a time at random.
    std::vector<int> size(p.cdes, p.min_size);
    for (int left = in_cdes - p.cdes * p.min_size; left > 0;) {
      const int k = rng.below(p.cdes);
      if (size[k] < p.max_size) ++size[k], --left;
    }
    // Seeds scattered by farthest-point sampling from a random start.
    std::vector<int> owner(n, -1), seeds{rng.below(n)};
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    while (static_cast<int>(seeds.size()) < p.cdes) {
      int far = 0;
      for (int i = 0; i < n; ++i) {
        dist[i] = std::min(dist[i], (out[i].x - out[seeds.back()].x).norm());
        if (dist[i] > dist[far]) far = i;
      }
      seeds.push_back(far);
    }
    std::vector<int> have(p.cdes, 1);
    for (int k = 0; k < p.cdes; ++k) owner[seeds[k]] = k;
    // Grow the blocks in turn, each by a random free neighbour of its own elements.
    bool grew = true;
    while (grew) {
      grew = false;
      for (int k = 0; k < p.cdes; ++k) {
        if (have[k] >= size[k]) continue;
        std::vector<int> frontier;
        for (int i = 0; i < n; ++i)
          if (owner[i] == k)
            for (int j : adj[i])
              if (owner[j] < 0) frontier.push_back(j);
        if (frontier.empty()) continue;
        std::sort(frontier.begin(), frontier.end());
        frontier.erase(std::unique(frontier.begin(), frontier.end()), frontier.end());
        owner[frontier[rng.below(static_cast<int>(frontier.size()))]] = k;
        ++have[k];
        grew = true;
      }
    }
    if (have == size) {
      for (int i = 0; i < n; ++i) out[i].cde = owner[i];
      return out;
    }
  }
  throw std::invalid_argument("no partition found in 1000 attempts; change the seed or sizes");
}

std::vector<ElementSpec<2>> element_polyline(const std::vector<Eigen::Vector2d>& points,
                                             double spacing, const ElementTemplate& t,
                                             std::int64_t first_id) {
  std::vector<ElementSpec<2>> out;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    auto seg = element_line(points[k], points[k + 1], spacing, t, 0);
    for (std::size_t q = k == 0 ? 0 : 1; q < seg.size(); ++q) {
      seg[q].id = first_id + static_cast<std::int64_t>(out.size());
      out.push_back(seg[q]);
    }
  }
  return out;
}

}  // namespace edem
