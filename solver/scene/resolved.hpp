// The resolved scene: the tree with every parameter the solver resolved written out,
// defaults included (scene.resolved.yaml repeats the run), and the tree as JSON (for
// summary.json). Geometry (elements, generators, walls, pore-spring rules, loads) is kept
// as written: it is expanded by the same code, so it gives the same elements.
#pragma once

#include <yaml-cpp/yaml.h>

#include <ostream>

#include "model/scene.hpp"

namespace edem {

template <int D>
YAML::Node resolved_tree(YAML::Node tree, const Scene<D>& s);
void to_json(std::ostream& o, const YAML::Node& n);

}  // namespace edem
