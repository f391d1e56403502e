// Bodies: the connected components of mobile elements joined by intact pore-springs.
// A CDE is one body until a crack splits it; wall elements belong to no body (-1).
#pragma once

#include <vector>

#include "core/state.hpp"
#include "engine/simulation.hpp"
#include "model/laws/bond/pore_spring.hpp"

namespace edem {

struct Bodies {
  std::vector<int> body_of;  // per element; bodies numbered by their lowest element index
  int count = 0;
};

// `order`: the elements' indices in the order the bodies are numbered by (a renumbered
// run's Simulation::input_order, so that a body has the number it would have had);
// empty, the state's order.
template <int D>
Bodies find_bodies(const State<D>& s, PoreSpringView<D> springs,
                   const std::vector<int>& order = {});

// A run's bodies now, numbered in the scene's order of its elements: a renumbered run's
// (Simulation::input_order) as the run's without renumbering would number them.
template <int D>
Bodies find_bodies(const Simulation<D>& sim) {
  return find_bodies<D>(sim.state(), sim.pore_springs(), sim.input_order());
}

}  // namespace edem
