// Bodies: the connected components of mobile elements joined by intact pore-springs.
// A CDE is one body until a crack splits it; wall elements belong to no body (-1).
#pragma once

#include <vector>

#include "edem/pore_spring.hpp"
#include "edem/state.hpp"

namespace edem {

struct Bodies {
  std::vector<int> body_of;  // per element; bodies numbered by their lowest element index
  int count = 0;
};

template <int D>
Bodies find_bodies(const State<D>& s, PoreSpringView<D> springs);

}  // namespace edem
