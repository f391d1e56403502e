// The pore-springs of a run (paper Sec. 2, eq. 3's F_p): the springs the scene's rules
// made, and the loops that evaluate the bond laws over them with their fracture checks
// (model/laws/bond/: pore_spring_2d.hpp between disks, sphere_bond.hpp between spheres).
// An undamped spring clear of both break criteria takes the short kernel (the law's
// springs alone, scalar or on lanes: engine/simd/bond_loops.hpp); every other one the
// reference law, which alone decides a break.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/huge_pages.hpp"
#include "engine/pair_target.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/scene.hpp"

namespace edem {

template <int D>
class Bonds {
 public:
  Bonds(const Scene<D>& scene, const State<D>& state);

  // Springs [lo, hi): forces into t, stored energy (with `energy`), breaks and the energy
  // they release.
  void forces(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy,
              const PairContext<D>& c);
  // Every spring through the reference law (none through the short kernel): for the
  // tests that hold the kernel to the law, bit for bit.
  void use_reference_law(bool on, const Scene<D>& scene);

  const HugeVector<PoreSpring<D>>& springs() const { return springs_; }
  // Some set turns element-springs off for its bonded pairs, and those of its springs
  // that hold (sorted, i < j): the contacts leave them out while they hold.
  bool without_contacts() const { return without_contacts_; }
  std::vector<std::pair<int, int>> bonded_only(const Scene<D>& scene) const;
  // The bond loop that makes the next step's first pass (Simulation::compute_forces)
  // takes the elements kOpenBlock at a time: a block's sums, centres and rotations (about
  // 300 kB) stay in the core's cache from its springs to its pass. blocks()[b] is the
  // first spring of element block b (b = 0 .. blocks, the last one past the end); empty
  // without springs, or unless every spring has i < j.
  static constexpr std::size_t kOpenBlock = 4096;
  const std::vector<std::size_t>& blocks() const { return blocks_; }

  // Each spring's force now, for outputs (the state is only read): its normal force
  // (compression positive), tangential force (2-D: along t, signed; 3-D: its magnitude)
  // and its magnitude, the rotational part's moment on i (2-D signed; 3-D: magnitude),
  // and where it acts; zero for a broken spring.
  struct Output {
    double fn = 0, fs = 0, fs_magnitude = 0, moment = 0;
    Vec<D> point = Vec<D>::Zero();
    Vec<D> on_i = Vec<D>::Zero();  // the force on i (springs and dashpots)
  };
  std::vector<Output> outputs(const PairContext<D>& c) const;
  void pair_forces(const PairContext<D>& c, std::vector<PairForce<D>>& out) const;

  std::size_t memory_bytes() const { return bytes_held(springs_); }
  void save(CheckpointWriter& out) const { out.vec(springs_); }
  void restore(CheckpointReader& in);

 private:
  template <bool Energy>
  void reference(std::size_t k, double turn, const Target<D>& t, SpringTally& tally,
                 const PairContext<D>& c);

  HugeVector<PoreSpring<D>> springs_;
  bool without_contacts_ = false;
  std::vector<std::uint8_t> lean_sets_;  // per set: undamped, no bending criterion
  // Per set, the short kernel's coefficients (beta with its margin).
  std::vector<law::BondCoef<double>> coefs_;
  std::vector<std::size_t> blocks_;
};

}  // namespace edem
