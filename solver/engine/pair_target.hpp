// What the pair loops (contacts.hpp, bonds.hpp) read and where they put their results.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "core/state.hpp"
#include "engine/element_sum.hpp"
#include "model/energy.hpp"
#include "model/laws/bond/breaks.hpp"
#include "model/laws/contact/pair_frame.hpp"
#include "model/scene.hpp"

namespace edem {

// The first pair found too deep (a contact that overlaps by more than
// stability.max_overlap): the step stops with it.
struct DeepOverlap {
  bool hit = false;
  int i = 0, j = 0;  // j = -1: a planar wall
  double overlap = 0;
};

// What the elements put on one planar wall in a force evaluation: the force, its dashpot
// share (for the wall's work and the dashpots' true loss when it moves, walls.hpp), and
// the touching contacts with their normal stiffness (a servo's gain).
template <int D>
struct WallLoad {
  Vec<D> force = Vec<D>::Zero();
  Vec<D> dashpot = Vec<D>::Zero();
  double stiffness = 0;
  int contacts = 0;
  void add(const WallLoad& o) {
    force += o.force, dashpot += o.dashpot, stiffness += o.stiffness, contacts += o.contacts;
  }
};

// Where a thread's pair loops put their forces (the state's sums with one thread), their
// energies, their breaks, a deep overlap and the planar walls' loads (one per wall).
template <int D>
struct Target {
  ElementSum<D>* sum;
  SpringTally* tally;
  std::vector<BreakEvent>* breaks;
  DeepOverlap* deep;
  WallLoad<D>* walls = nullptr;
};

// What a force evaluation reads besides the pairs: the scene and the state, the
// second-order scheme's dashpot velocities (null in the half-step scheme) and the gap
// within which a pair may touch during the step's time cell, the smallest radius (the
// deep-overlap screen), whether any dashpot books its work, whether the vector loops
// run, and the time (for break events).
template <int D>
struct PairContext {
  const Scene<D>* scene;
  const State<D>* state;
  const Vec<D>* v_full;
  const Spin<D>* omega_full;
  double gap_screen, r_min;
  bool dashpots, simd, second_order;
  int lanes;  // with simd: 4 (AVX2) or 8 (AVX-512, the 3-D contact law)
  double time;
  std::int64_t steps;
};

// One force between a pair at the current state, for outputs (contacts.csv, force
// chains): an element-spring at a contact (with another element or a planar wall) or an
// intact pore-spring. Normal force compression positive, dashpots included.
template <int D>
struct PairForce {
  // In the order of contacts.csv's kind labels (io/output_tables.cpp), its HDF5 codes.
  enum class Kind { ElementSpring, PlanarWall, PoreSpring };
  Kind kind = Kind::ElementSpring;
  int i = 0;
  int j = 0;                      // element index; for a planar wall, the wall's index
  Vec<D> point = Vec<D>::Zero();  // where the force acts
  double fn = 0, ft = 0;          // normal (compression positive), tangential magnitude, N
  Vec<D> on_i = Vec<D>::Zero();   // the force on i, N (on j: its opposite)
};

// A force on i at the pair's common point, its opposite on j, into the force and moment
// sums given: i turns by l_i n x on_i, j by l_j n x on_i (3-D: one cross product for both).
template <int D>
[[gnu::always_inline]] inline void add_at_common_point(Vec<D>& fi, Vec<D>& fj, Spin<D>& mi,
                                                       Spin<D>& mj, const PairFrame<D>& f,
                                                       const Vec<D>& on_i) {
  fi += on_i;
  fj -= on_i;
  if constexpr (D == 3) {
    const Vec<D> c = f.n.cross(on_i);
    mi += f.li * c;
    mj += f.lj * c;
  } else {
    mi += cross(Vec<D>(f.li * f.n), on_i);
    mj += cross(Vec<D>(f.lj * f.n), on_i);
  }
}
// ... into the sums (apply_pair) or their dashpot shares (apply_dashpot).
template <int D>
[[gnu::always_inline]] inline void apply_pair(const Target<D>& t, int i, int j,
                                              const PairFrame<D>& f, const Vec<D>& on_i) {
  auto &si = t.sum[i], &sj = t.sum[j];
  add_at_common_point<D>(si.force, sj.force, si.moment, sj.moment, f, on_i);
}
template <int D>
[[gnu::always_inline]] inline void apply_dashpot(const Target<D>& t, int i, int j,
                                                 const PairFrame<D>& f, const Vec<D>& on_i) {
  auto &si = t.sum[i], &sj = t.sum[j];
  add_at_common_point<D>(si.dashpot_force, sj.dashpot_force, si.dashpot_moment, sj.dashpot_moment,
                         f, on_i);
}

}  // namespace edem
