// Element state as contiguous arrays (structure of arrays) for the hot loop.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/huge_pages.hpp"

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
};

}  // namespace edem
