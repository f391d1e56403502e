// A scene's contact-law coefficients for its model M, in one table that the pair loops
// (engine/contacts.cpp) and the critical step (critical_step.cpp) both read: per pair of
// materials (a x n + b), and per planar wall and material (w x n + b; a wall's own
// friction, planar_walls[].mu, set on both sides, so that their mean is it).
#pragma once

#include <cstddef>
#include <vector>

#include "model/scene.hpp"

namespace edem {

template <class M, int D>
struct ContactTable {
  using Coef = typename M::template Coef<double>;
  std::vector<Coef> pairs, walls;

  explicit ContactTable(const Scene<D>& scene) {
    const std::size_t nm = scene.materials.size();
    const auto& o = scene.contact_law.options;
    pairs.reserve(nm * nm);
    for (std::size_t a = 0; a < nm; ++a)
      for (std::size_t b = 0; b < nm; ++b)
        pairs.push_back(M::between(scene.materials[a], scene.materials[b], o));
    for (const auto& w : scene.planar_walls)
      for (std::size_t b = 0; b < nm; ++b) {
        Material mw = scene.materials[w.material], mb = scene.materials[b];
        if (w.mu >= 0) mw.mu = mb.mu = w.mu;
        walls.push_back(M::between(mw, mb, o));
      }
  }
};

}  // namespace edem
