// The hot loops four pairs at a time (AVX2, in their own translation unit, compiled with
// -mavx2 and without FMA, chosen at run time where the processor has AVX2). Each lane
// takes the scalar kernel's operations in its order, and the sums are scattered one lane
// after another in pair order: the results are the scalar kernel's to the bit, on any
// machine. The unit sees only raw arrays (no Eigen, no inline function shared with the
// rest of the program compiled for AVX2), so that nothing it instantiates can stand in
// for the baseline code on a processor without AVX2.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/element_sum.hpp"
#include "engine/neighbor_list.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/laws/contact/element_spring.hpp"

namespace edem::simd {

// Whether this build has the AVX2 kernels (4 lanes) and this processor runs them; and
// the AVX-512 ones (8 lanes, the 3-D loops: contact law, bond law, element pass).
bool avx2_available();
bool avx512_available();

// Which doubles of an ElementSum<D> hold its force, dashpot force, moment and dashpot
// moment.
template <int D>
struct SumLayout {
  static constexpr std::size_t size = sizeof(ElementSum<D>) / sizeof(double);
  static constexpr std::size_t force = offsetof(ElementSum<D>, force) / sizeof(double);
  static constexpr std::size_t dashpot_force =
      offsetof(ElementSum<D>, dashpot_force) / sizeof(double);
  static constexpr std::size_t moment = offsetof(ElementSum<D>, moment) / sizeof(double);
  static constexpr std::size_t dashpot_moment =
      offsetof(ElementSum<D>, dashpot_moment) / sizeof(double);
};

// The bond loops' inputs in dimension D: the centres and rotations (2-D: an angle; 3-D:
// a unit quaternion, x, y, z, w) as arrays of doubles, the springs, the sums, and per set
// the short kernel's coefficients and whether the set's springs may take it (`lean`:
// undamped, no bending criterion). The loops run the pore-spring's springs on lanes
// (pore_spring_2d.hpp, sphere_bond.hpp).
//
// Where a 3-D spring's fields are, as the baseline units lay PoreSpring<3> out (bonds.cpp
// fills it with offsetof): a vector unit compiles Eigen's quaternion with a wider
// alignment, so it must not lay the spring out itself. Its size, and the byte offsets of
// its rest record (four doubles: d0, li0, k_pb, k_pt) and of its two frames; i, j, set
// and intact lead it (SpringHead), before any Eigen member.
struct SpringLayout {
  std::size_t size, rest, frame_i, frame_j;
};
struct SpringHead {
  int i, j, set;
  bool intact;
};
template <int D>
struct BondLoop {
  const double* x;
  const double* rotation;
  PoreSpring<D>* springs;
  SpringLayout layout;  // 3-D
  ElementSum<D>* sum;
  const law::BondCoef<double>* coefs;
  const std::uint8_t* lean;
  bool one_set;  // every spring is of set 0, a lean one
  bool energy;   // add the stored energy to *elastic_pore
  double* elastic_pore;
};
// Where a bond loop stopped (bond_loops.hpp): at spring `at` for the reference law (not
// lean, or near a break; 2-D: its line turned by `turn`), at a group of `count` springs
// for the lane of one (a broken spring among them; 2-D: a turn beyond the series; or the
// last group of fewer), or done. *elastic_pore holds the loop's sum so far.
struct BondStop {
  enum Kind { Done, Reference, Group };
  std::size_t at, count;
  double turn;
  Kind kind;
};

BondStop pore_springs_avx2(std::size_t lo, std::size_t hi, const BondLoop<2>& loop);
BondStop pore_springs_3d_avx2(std::size_t lo, std::size_t hi, const BondLoop<3>& loop);
BondStop pore_springs_3d_avx512(std::size_t lo, std::size_t hi, const BondLoop<3>& loop);

// The contact loops' inputs in dimension D for contact model M (element_spring.hpp; the
// half-step dashpot scheme): the state as arrays of doubles (x, v: D an element; omega: 1
// in 2-D, 3 in 3-D; the inverse masses and inertias, which a model with kinematics reads),
// the law's coefficients per material pair (material[i] x n_materials + material[j]), the
// neighbour entries and the sums. The loops run M on lanes: its operations in the scalar
// loops' order, so the same bits.
template <int D, class M>
struct ContactInputs {
  using Coef = typename M::template Coef<double>;
  using Entry = typename NeighborList<D, typename M::template History<double, D>>::Entry;
  const double *x, *v, *omega, *radius, *inv_mass, *inv_inertia;
  const int* material;
  int n_materials;
  const Coef* laws;
  Entry* entries;
  ElementSum<D>* sum;
  double dt, max_overlap;
  bool one_law, energy, dashpots;
  // In and out: the running sums, added to in the scalar loop's order (elastic only with
  // `energy`; dissipated: slip and released springs; the couples' account of their loss,
  // models with couples), and the first entry too deep (`none` while there is none) with
  // its overlap.
  double elastic, dissipated;
  CoupleLoss couples;
  std::size_t deep_at, none;
  double deep_overlap;
};

// The 2-D contact loop over entries [lo, hi) (ContactsOf::contacts_2d), in either dashpot
// scheme: the second-order one reads the full-step velocities (v_full: 2 an element,
// omega_full: 1) and takes in the pairs apart by less than gap_screen.
template <class M>
struct ContactLoop : ContactInputs<2, M> {
  double deep_screen;
  bool second_order;
  const double *v_full, *omega_full;
  double gap_screen;
};

// The 3-D contact law over one block of touching entries (ContactsOf::contacts_3d has
// screened the block: the entries listed touch, and the others' histories are released).
template <class M>
struct ContactLoop3 : ContactInputs<3, M> {
  const std::uint32_t* touching;  // the block's touching entries, in entry order
  std::size_t count;
};

// The 3-D screen (ContactsOf::contacts_3d's first pass over a block of entries): from
// entry `from` on, a group of lanes at a time, it lists the entries in contact (d^2 <
// reach^2, or a NaN distance) in `touching`, and those apart whose history is not all
// zero bits in `held` (among them every spring the law's `holds`), both in entry order,
// for the caller to release those that hold. It stops
// before `to`, or before a group could overfill either list (`capacity` each), and
// leaves `from` where it stopped: the rest is the scalar screen's.
template <class M>
struct Screen3 {
  const double *x, *radius;
  const typename ContactInputs<3, M>::Entry* entries;
  std::size_t from, to;
  std::uint32_t *touching, *held;
  std::size_t capacity;
  std::size_t count, held_count;  // in and out: the lists' lengths
};

// The entry points, one overload a contact model (EDEM_FOR_EACH_CONTACT_MODEL): plain
// functions, so that each unit defines them once with strong linkage.
#define EDEM_CONTACT_ENTRIES(M)                                             \
  void contacts_avx2(std::size_t lo, std::size_t hi, ContactLoop<M>& loop); \
  void contacts_3d_avx2(ContactLoop3<M>& loop);                             \
  void contacts_3d_avx512(ContactLoop3<M>& loop);                           \
  void screen_3d_avx2(Screen3<M>& screen);                                  \
  void screen_3d_avx512(Screen3<M>& screen);
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_CONTACT_ENTRIES)
#undef EDEM_CONTACT_ENTRIES

// The 3-D first pass over the elements (Simulation::open_elements, undamped, every element
// mobile): the last step's closing half-kick (`close`), the half-kick, the drift and the
// quaternion step, the sums zeroed. The state as arrays of doubles: x, v, omega,
// x_at_build 3 an element; rotation 4 (Eigen's order: x, y, z, w).
struct ElementPass3 {
  double *x, *v, *omega, *rotation;
  ElementSum<3>* sum;
  const double *x_at_build, *inv_mass, *inv_inertia;
  double g[3];
  double half, dt;  // half = dt / 2
  bool close, dashpots;
  // In and out: the dashpots' work in the closing and the opening half-kicks (added in
  // element order), the largest step and drift since the list was built, squared.
  double closing, lost, step2, disp2;
};

// Elements [k, end) (end - k a multiple of the lanes, 4 or 8), a group at a time;
// returns where it stopped: end, or the first of a group with a turn beyond the
// quaternion step's series, left untouched for the scalar pass.
std::size_t open_elements_3d_avx2(std::size_t k, std::size_t end, ElementPass3& pass);
std::size_t open_elements_3d_avx512(std::size_t k, std::size_t end, ElementPass3& pass);

}  // namespace edem::simd
