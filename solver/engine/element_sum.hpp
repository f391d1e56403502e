// What the pair loops add up on each element.
#pragma once

#include "core/geometry.hpp"

namespace edem {

// What the pair loops add up on one element: the force and moment (eq. 3), and the
// dashpots' share of them, kept for their exact energy booking in the kicks. One record
// per element, so that the hot loops reach all four through one pointer and one cache
// line.
template <int D>
struct ElementSum {
  Vec<D> force;
  Vec<D> dashpot_force;
  Spin<D> moment;
  Spin<D> dashpot_moment;
  static ElementSum zero() {
    return {Vec<D>::Zero(), Vec<D>::Zero(), zero_spin<D>(), zero_spin<D>()};
  }
};

}  // namespace edem
