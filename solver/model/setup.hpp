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

}  // namespace edem
