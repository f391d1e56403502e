// What a scene sets up before the first step: the elements' state (perturbed places,
// masses from the materials) and the pore-springs its rules make.
#pragma once

#include <vector>

#include "core/state.hpp"
#include "model/laws/bond/pore_spring.hpp"
#include "model/scene.hpp"

namespace edem {

// The state at set-up: mobile elements at their perturbed places (Scene::perturb), wall
// elements fixed, masses and inertias from the materials.
template <int D>
State<D> make_state(const Scene<D>& scene);

// Pore-springs made at set-up from the scene's rules (first matching rule wins) and
// explicit lists. Throws ConfigError naming the rule for a listed pair that is unknown.
template <int D>
std::vector<PoreSpring<D>> make_pore_springs(const Scene<D>& scene, const State<D>& state);

// The elements in cell order, for the renumbering at set-up (Simulation): cells a mean
// diameter wide over the elements' bounding box, taken x fastest, then y (then z), and
// within a cell in the scene's order; what LAMMPS's atom sort does with its bins. The
// pair loops then read their elements' rows from a few nearby stretches of memory
// whatever order the scene lists them in (measured: a shuffled 3-D lattice of 1e5 spheres
// steps at the ordered lattice's rate in this order, and 25 % slower, 45 % bonded,
// without). Returns, for each place of the new order, the element's index in `elements`.
template <int D>
std::vector<int> cell_order(const std::vector<ElementSpec<D>>& elements);

}  // namespace edem
