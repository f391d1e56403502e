// The element-springs of a run (paper Sec. 2, eq. 3's F_e): the contact law's
// coefficients per pair of materials, the Verlet list of pairs in reach with each
// contact's history, the planar walls' histories and near lists, and the loops that
// evaluate the contact law (model/laws/contact/element_spring.hpp) over them: 2-D and 3-D,
// in the half-step and the second-order dashpot schemes, scalar or on lanes
// (engine/simd/contact_loops.hpp; the same bits).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "core/checkpoint.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_target.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem::simd {
template <int D>
struct ContactInputs;
}  // namespace edem::simd

namespace edem {

template <int D>
class Contacts {
 public:
  Contacts(const Scene<D>& scene, std::size_t elements);

  // The Verlet list at the state now (the pairs of `exclude` left out: sorted, i < j), and
  // each planar wall's list of the `mobile` elements that can reach it before the next
  // build (no element moves more than skin / 2 until then).
  void rebuild(const PairContext<D>& c, double skin,
               const std::vector<std::pair<int, int>>& exclude, const std::vector<int>& mobile);
  // Element-springs between elements at entries [lo, hi), and with the planar walls for
  // elements [e0, e1): forces into t, stored energy (with `energy`) and dissipation.
  void between_elements(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy,
                        const PairContext<D>& c);
  void with_walls(std::size_t e0, std::size_t e1, const Target<D>& t, const PairContext<D>& c);
  // Every contact's force now (elements and planar walls), for outputs: the law at the
  // state with dt = 0 (the histories are not advanced).
  void pair_forces(const PairContext<D>& c, std::vector<PairForce<D>>& out) const;

  const NeighborList<D>& neighbors() const { return neighbors_; }
  std::size_t memory_bytes() const;
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in, std::size_t elements);

 private:
  template <bool Energy, bool OneLaw, bool SecondOrder>
  void contacts_2d(std::size_t lo, std::size_t hi, const Target<D>& t, const PairContext<D>& c);
  template <bool Energy, bool OneLaw>
  void contacts_3d(std::size_t lo, std::size_t hi, const Target<D>& t, const PairContext<D>& c);
  void contacts_avx2(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy, bool one_law,
                     const PairContext<D>& c);
  void contact_inputs(simd::ContactInputs<D>& in, const Target<D>& t, bool energy, bool one_law,
                      const PairContext<D>& c);

  std::vector<ContactCoef> laws_;       // materials x materials
  std::vector<ContactCoef> wall_laws_;  // per planar wall x materials
  NeighborList<D> neighbors_;
  std::vector<std::vector<ContactHistory<D>>> wall_history_;  // per planar wall, per element
  // Per planar wall, the mobile elements within r + skin of it at the last neighbour-list
  // build: until the next build nothing else can reach it.
  std::vector<std::vector<int>> wall_near_;
};

}  // namespace edem
