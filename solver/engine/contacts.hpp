// The element-springs of a run (paper Sec. 2, eq. 3's F_e): the contact law's
// coefficients per pair of materials, the Verlet list of pairs in reach with each
// contact's history, the planar walls' histories and near lists, and the loops that
// evaluate the contact law (model/laws/contact/element_spring.hpp) over them: 2-D and 3-D,
// in the half-step scheme the loops over lanes (engine/simd/contact_loops.hpp: one pair at
// a time, or four or eight, the same bits), and the 2-D second-order scheme's loop. The
// loops are written once over the scene's contact model (ContactsOf<D, Model>);
// `Contacts` holds the one the scene's contact_law names.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <variant>
#include <vector>

#include "core/checkpoint.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_target.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem::simd {
template <int D, class M>
struct ContactInputs;
}  // namespace edem::simd

namespace edem {

template <int D, class Model>
class ContactsOf {
 public:
  using Coef = typename Model::template Coef<double>;
  using History = typename Model::template History<double, D>;
  using Neighbors = NeighborList<D, History>;

  ContactsOf(const Scene<D>& scene, std::size_t elements);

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

  // The touching element-springs between the elements marked in `member` (a group of
  // wall elements) and the others: their count and summed normal stiffness (a servo's
  // gain, walls.hpp).
  std::pair<int, double> touching_stiffness(const std::vector<std::uint8_t>& member,
                                            const PairContext<D>& c) const;

  const Neighbors& neighbors() const { return neighbors_; }
  std::size_t memory_bytes() const;
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in, std::size_t elements);

 private:
  // The loops over lanes (of one, or the vector loops').
  void contacts_2d(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy, bool one_law,
                   const PairContext<D>& c);
  template <bool Energy>
  void contacts_3d(std::size_t lo, std::size_t hi, const Target<D>& t, const PairContext<D>& c);
  void contact_inputs(simd::ContactInputs<D, Model>& in, const Target<D>& t, bool energy,
                      bool one_law, const PairContext<D>& c);

  std::vector<Coef> laws_;       // materials x materials
  std::vector<Coef> wall_laws_;  // per planar wall x materials
  Neighbors neighbors_;
  std::vector<std::vector<History>> wall_history_;  // per planar wall, per element
  // Per planar wall, the mobile elements within r + skin of it at the last neighbour-list
  // build: until the next build nothing else can reach it.
  std::vector<std::vector<int>> wall_near_;
};

// The scene's element-springs: ContactsOf the model its contact_law names.
template <int D>
class Contacts {
 public:
  Contacts(const Scene<D>& scene, std::size_t elements)
      : impl_(with_contact_model(scene.contact_law, [&](auto model) -> Impl {
          return Impl(std::in_place_type<ContactsOf<D, typename decltype(model)::type>>, scene,
                      elements);
        })) {}

  // f(the ContactsOf held).
  template <class F>
  decltype(auto) visit(F&& f) {
    return std::visit(f, impl_);
  }
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(f, impl_);
  }

  void rebuild(const PairContext<D>& c, double skin,
               const std::vector<std::pair<int, int>>& exclude, const std::vector<int>& mobile) {
    visit([&](auto& k) { k.rebuild(c, skin, exclude, mobile); });
  }
  void between_elements(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy,
                        const PairContext<D>& c) {
    visit([&](auto& k) { k.between_elements(lo, hi, t, energy, c); });
  }
  void with_walls(std::size_t e0, std::size_t e1, const Target<D>& t, const PairContext<D>& c) {
    visit([&](auto& k) { k.with_walls(e0, e1, t, c); });
  }
  void pair_forces(const PairContext<D>& c, std::vector<PairForce<D>>& out) const {
    visit([&](const auto& k) { k.pair_forces(c, out); });
  }
  std::pair<int, double> touching_stiffness(const std::vector<std::uint8_t>& member,
                                            const PairContext<D>& c) const {
    return visit([&](const auto& k) { return k.touching_stiffness(member, c); });
  }
  // The Verlet list's size, build count, positions at the last build and rebuild threshold.
  std::size_t pair_count() const {
    return visit([](const auto& k) { return k.neighbors().entries().size(); });
  }
  int builds() const {
    return visit([](const auto& k) { return k.neighbors().builds(); });
  }
  const HugeVector<Vec<D>>& positions_at_build() const {
    return visit([](const auto& k) -> const HugeVector<Vec<D>>& {
      return k.neighbors().positions_at_build();
    });
  }
  double rebuild_threshold2() const {
    return visit([](const auto& k) { return k.neighbors().rebuild_threshold2(); });
  }
  std::size_t memory_bytes() const {
    return visit([](const auto& k) { return k.memory_bytes(); });
  }
  void save(CheckpointWriter& out) const {
    visit([&](const auto& k) { k.save(out); });
  }
  void restore(CheckpointReader& in, std::size_t elements) {
    visit([&](auto& k) { k.restore(in, elements); });
  }

 private:
  template <class... M>
  static std::variant<ContactsOf<D, M>...> variant_of(ContactModels<M...>);
  // One ContactsOf for each model (AllContactModels).
  using Impl = decltype(variant_of(AllContactModels{}));
  Impl impl_;
};

}  // namespace edem
