// Element state as contiguous arrays (structure of arrays) for the hot loop.
#pragma once

#include <cstdint>
#include <vector>

#include "edem/geometry.hpp"
#include "edem/huge_pages.hpp"
#include "edem/scene.hpp"

namespace edem {

template <int D>
struct State {
  // What the step streams, on huge pages (huge_pages.hpp).
  HugeVector<Vec<D>> x, v;
  HugeVector<Rotation<D>> rotation;  // angle (2-D), unit quaternion (3-D)
  HugeVector<Spin<D>> omega;
  HugeVector<double> radius, mass, inv_mass, inv_inertia;
  HugeVector<int> material;
  std::vector<int> group, cde;
  std::vector<std::uint8_t> wall;  // wall elements are fixed: contacts only, never move
  std::vector<std::int64_t> id;

  std::size_t size() const { return x.size(); }

  static State from_scene(const Scene<D>& scene) {
    State s;
    const std::size_t n = scene.elements.size();
    s.x.resize(n);
    s.v.resize(n);
    s.rotation.assign(n, identity_rotation<D>());
    s.omega.resize(n);
    s.radius.resize(n);
    s.mass.resize(n);
    s.inv_mass.resize(n);
    s.inv_inertia.resize(n);
    s.material.resize(n);
    s.group.resize(n);
    s.cde.resize(n);
    s.wall.resize(n);
    s.id.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& e = scene.elements[i];
      s.x[i] = e.wall ? e.x : Vec<D>(e.x + perturbation_of<D>(scene.perturb, e.id, e.r));
      s.v[i] = e.wall ? Vec<D>::Zero() : e.v;
      s.omega[i] = e.wall ? zero_spin<D>() : e.omega;
      s.radius[i] = e.r;
      s.mass[i] = Dim<D>::mass(scene.materials[e.material].rho, e.r);
      s.inv_mass[i] = e.wall ? 0.0 : 1.0 / s.mass[i];
      s.inv_inertia[i] = e.wall ? 0.0 : 1.0 / Dim<D>::inertia(s.mass[i], e.r);
      s.material[i] = e.material;
      s.group[i] = e.group;
      s.cde[i] = e.cde;
      s.wall[i] = e.wall ? 1 : 0;
      s.id[i] = e.id;
    }
    return s;
  }
};

}  // namespace edem
