// Neighbour search: a uniform cell grid gives every pair closer than r_i + r_j + reach
// in time linear in the element count (the Verlet list of the engine, the overlap checks
// of a scene and the pore-springs' rules all start from it).
#pragma once

#include <utility>
#include <vector>

#include "core/state.hpp"

namespace edem {

// All pairs (i < j) with |x_i - x_j| < r_i + r_j + reach, sorted; wall-wall pairs
// (which never interact) are left out.
template <int D>
std::vector<std::pair<int, int>> pairs_within(const State<D>& s, double reach);

}  // namespace edem
