// Pore-springs (paper Sec. 2, Meguro's model): bonds between element pairs with normal,
// tangential and rotational springs and dashpots, acting in tension and compression. The
// tangential force acts at the pair's common point and the rotational spring resists the
// pair's relative rotation, so a bonded cluster (a CDE) transmits moments and turns as
// one body. Fracture is checked every step: normal by the critical ratio beta of centre
// distance to initial distance, tangential by Coulomb's |F_s| > C_EDEM + mu F_n
// (compression positive). A broken spring is gone.
//
// Here: what a spring holds (its rest geometry, made at set-up: model/setup.cpp) and its
// modes for the critical step. The laws: pore_spring_2d.hpp (between disks) and
// sphere_bond.hpp (between spheres); their break criteria: breaks.hpp.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "core/state.hpp"
#include "model/energy.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"
#include "model/stiffness.hpp"

namespace edem {

// 80 bytes in 2-D (static_assert below), read in order by the bond loop.
template <int D>
struct PoreSpring {
  int i = 0, j = 0;
  int set = 0;
  bool intact = true;
  // The reference direction from i to j (when made: then), and the line's unwrapped turn
  // at it: the turn now is turn_ref plus the angle from n_ref (bond_turn). The reference
  // moves only when that angle leaves the series' range, so a step reads the spring and
  // most steps write nothing back. n_ref, on its 16-byte boundary, needs no padding.
  Vec<D> n_ref = Vec<D>::Zero();
  double d0 = 0;   // centre distance when the spring was made
  double li0 = 0;  // lever arm of i to the common point then (j's is d0 - li0)
  double k_r = 0;  // rotational stiffness, N m/rad (the set's, resolved)
  Spin<D> rot_i0 = zero_spin<D>(), rot_j0 = zero_spin<D>();  // element rotations then
  Spin<D> turn_ref = zero_spin<D>();  // turn of the line of centres at n_ref, unwrapped
  // j's lever arm then: as computed when the spring was made (li0 + lj0 = d0 exactly).
  double lj0() const { return d0 - li0; }
};
static_assert(sizeof(PoreSpring<2>) == 80);

// Between spheres (3-D; the law is in sphere_bond.hpp). Each element carries a copy of
// the bond's frame from when it was made (e1 along the line of centres then): element
// i's copy now is the rotation q_i frame_i, so a frame turns with its element and the
// law reads the pair's relative rotation, and the line's turn relative to each, from the
// two copies and the line now.
template <>
struct PoreSpring<3> {
  int i = 0, j = 0;
  int set = 0;
  bool intact = true;
  double d0 = 0;    // centre distance when made
  double li0 = 0;   // lever arm of i to the common point then (j's is d0 - li0)
  double k_pb = 0;  // bending stiffness, N m/rad (the set's, resolved)
  double k_pt = 0;  // twisting stiffness, N m/rad (the set's, resolved)
  Eigen::Quaterniond frame_i = Eigen::Quaterniond::Identity();  // q_i(made)^-1 f
  Eigen::Quaterniond frame_j = Eigen::Quaterniond::Identity();  // q_j(made)^-1 f
  double lj0() const { return d0 - li0; }
};

namespace law {

// The short kernel's coefficients of a set (both bond laws: pore_spring_2d.hpp,
// sphere_bond.hpp): the normal and shear springs, and the break criteria with a margin.
// It takes a spring only when the spring is clear of both criteria by a relative
// kBreakScreen (d > beta (1 - m) d0, |F_s| (1 + m) > C + mu F_n send it to the reference
// law, which alone decides a break): the scalar and the vector kernel screen alike.
inline constexpr double kBreakScreen = 1e-12;
template <class T>
struct BondCoef {
  T k_pn, k_ps;  // N/m
  T beta;        // beta (1 - kBreakScreen)
  T cohesion, mu;
};
inline BondCoef<double> bond_coef(const PoreSpringSet& p) {
  return {p.k_pn, p.k_ps, p.beta * (1 - kBreakScreen), p.cohesion, p.mu};
}
}  // namespace law

// For the time-step bound: a pore-spring's modes, the set's normal and shear springs and
// dashpots, and moment springs kr (2-D: rotational; 3-D: bending) and kt (3-D: twisting),
// each with the set's eta_pr.
template <int D>
PairStiffness pore_spring_modes(const PoreSpringSet& set, double kr, double kt) {
  PairStiffness law{{set.k_pn, set.eta_pn}, {set.k_ps, set.eta_ps}, {kr, set.eta_pr}, {}};
  if constexpr (D == 3) law.twist = {kt, set.eta_pr};
  return law;
}
// Those of a spring as it was made (its moment stiffnesses resolved per spring) ...
inline PairStiffness pore_spring_stiffness(const PoreSpringSet& set, const PoreSpring<2>& p) {
  return pore_spring_modes<2>(set, p.k_r, 0);
}
inline PairStiffness pore_spring_stiffness(const PoreSpringSet& set, const PoreSpring<3>& p) {
  return pore_spring_modes<3>(set, p.k_pb, p.k_pt);
}
// ... and of a spring of `set` between radii ri and rj, as make_pore_springs resolves it
// (the pair estimate of the critical step, before any spring exists).
template <int D>
PairStiffness pore_spring_stiffness(const PoreSpringSet& set, double ri, double rj) {
  if constexpr (D == 2) return pore_spring_modes<2>(set, set.rotational_stiffness(ri, rj), 0);
  return pore_spring_modes<3>(set, set.bending_stiffness(ri, rj), set.twisting_stiffness(ri, rj));
}

// Pore-springs read in place from any contiguous array (D deduced from the other
// arguments).
template <int D>
using PoreSpringView = std::type_identity_t<std::span<const PoreSpring<D>>>;

}  // namespace edem
