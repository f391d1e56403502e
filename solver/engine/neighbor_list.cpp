#include "engine/neighbor_list.hpp"

namespace edem {

template <int D, class History>
void NeighborList<D, History>::build(const State<D>& s, double skin,
                                     const std::vector<std::pair<int, int>>& exclude) {
  skin_ = skin;
  const auto pairs = pairs_within(s, skin);
  HugeVector<Entry> next;
  next.reserve(pairs.size());
  // All three lists are sorted by (i, j): carry each surviving pair's history over.
  auto old = entries_.begin();
  auto skip = exclude.begin();
  for (const auto& [i, j] : pairs) {
    while (skip != exclude.end() && *skip < std::pair{i, j}) ++skip;
    if (skip != exclude.end() && *skip == std::pair{i, j}) continue;
    while (old != entries_.end() && (old->i < i || (old->i == i && old->j < j))) ++old;
    const bool kept = old != entries_.end() && old->i == i && old->j == j;
    next.push_back({i, j, kept ? old->history : History::zero()});
  }
  entries_ = std::move(next);
  x_at_build_.assign(s.x.begin(), s.x.end());
  ++builds_;
}

// Each contact model's history (element_spring.hpp).
#define EDEM_NEIGHBORS(M)                                \
  template class NeighborList<2, M::History<double, 2>>; \
  template class NeighborList<3, M::History<double, 3>>;
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_NEIGHBORS)
#undef EDEM_NEIGHBORS

}  // namespace edem
