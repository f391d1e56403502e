#include "core/grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace edem {

template <int D>
std::vector<std::pair<int, int>> pairs_within(const State<D>& s, double reach) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(s.size());
  if (n < 2) return out;

  Vec<D> lo = s.x[0], hi = s.x[0];
  double r_max = 0;
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(s.x[i]);
    hi = hi.cwiseMax(s.x[i]);
    r_max = std::max(r_max, s.radius[i]);
  }
  // Cells at least as wide as the longest interaction, and never many more cells than
  // elements (a far-flung element must not blow up the grid's memory).
  double h = 2 * r_max + reach;
  const double cap = 2.0 * n + 64;
  for (;;) {
    double cells = 1;
    for (int k = 0; k < D; ++k) cells *= std::floor((hi[k] - lo[k]) / h) + 1;
    if (cells <= cap) break;
    h *= 1.5;
  }
  std::array<std::int64_t, D> dims;
  std::int64_t ncell = 1;
  for (int k = 0; k < D; ++k) {
    dims[k] = static_cast<std::int64_t>(std::floor((hi[k] - lo[k]) / h)) + 1;
    ncell *= dims[k];
  }
  auto coord = [&](const Vec<D>& x, int k) {
    return std::min<std::int64_t>(static_cast<std::int64_t>((x[k] - lo[k]) / h), dims[k] - 1);
  };
  std::vector<std::int64_t> cell_of(n);
  std::vector<std::int64_t> start(ncell + 1, 0);
  for (int i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (int k = D - 1; k >= 0; --k) c = c * dims[k] + coord(s.x[i], k);
    cell_of[i] = c;
    ++start[c + 1];
  }
  for (std::int64_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  std::vector<int> items(n);
  {
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) items[fill[cell_of[i]]++] = i;
  }

  std::vector<int> found;
  for (int i = 0; i < n; ++i) {
    std::array<std::int64_t, D> ci;
    for (int k = 0; k < D; ++k) ci[k] = coord(s.x[i], k);
    found.clear();
    // Visit the 3^D cells around i's cell.
    std::array<int, D> off;
    off.fill(-1);
    for (;;) {
      bool inside = true;
      std::int64_t c = 0;
      for (int k = D - 1; k >= 0; --k) {
        const std::int64_t q = ci[k] + off[k];
        if (q < 0 || q >= dims[k]) inside = false;
        c = c * dims[k] + q;
      }
      if (inside) {
        for (std::int64_t p = start[c]; p < start[c + 1]; ++p) {
          const int j = items[p];
          if (j <= i || (s.wall[i] && s.wall[j])) continue;
          const double reach_ij = s.radius[i] + s.radius[j] + reach;
          if ((s.x[j] - s.x[i]).squaredNorm() < reach_ij * reach_ij) found.push_back(j);
        }
      }
      int k = 0;
      while (k < D && ++off[k] > 1) off[k++] = -1;
      if (k == D) break;
    }
    std::sort(found.begin(), found.end());
    for (int j : found) out.emplace_back(i, j);
  }
  return out;
}

template std::vector<std::pair<int, int>> pairs_within<2>(const State<2>&, double);
template std::vector<std::pair<int, int>> pairs_within<3>(const State<3>&, double);

}  // namespace edem
