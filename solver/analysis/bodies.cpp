#include "analysis/bodies.hpp"

#include <numeric>

namespace edem {

template <int D>
Bodies find_bodies(const State<D>& s, PoreSpringView<D> springs, const std::vector<int>& order) {
  const int n = static_cast<int>(s.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& p : springs) {
    if (!p.intact || s.wall[p.i] || s.wall[p.j]) continue;
    const int a = root(p.i), b = root(p.j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  Bodies out;
  out.body_of.assign(n, -1);
  std::vector<int> label(n, -1);
  for (int k = 0; k < n; ++k) {
    const int i = order.empty() ? k : order[k];
    if (s.wall[i]) continue;
    const int r = root(i);
    if (label[r] < 0) label[r] = out.count++;
    out.body_of[i] = label[r];
  }
  return out;
}

template Bodies find_bodies<2>(const State<2>&, PoreSpringView<2>, const std::vector<int>&);
template Bodies find_bodies<3>(const State<3>&, PoreSpringView<3>, const std::vector<int>&);

}  // namespace edem
