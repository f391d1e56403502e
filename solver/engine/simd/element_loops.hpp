// The 3-D first pass over the elements on lanes (L::width consecutive elements a group,
// Simulation::open_elements, undamped, every element mobile): the last step's closing
// half-kick, the half-kick, the drift and the quaternion step (element_step.hpp, the
// scalar pass's code), the sums zeroed. The dashpots' work is added element by element,
// as the scalar pass adds it. A group with a turn beyond the quaternion step's series is
// left untouched, for the scalar pass.
#pragma once

#include <cstddef>

#include "engine/element_step.hpp"
#include "engine/simd/kernels.hpp"

namespace edem::simd {
namespace {

template <class L, bool Close>
std::size_t element_loop_3d(std::size_t k, std::size_t end, ElementPass3& in) {
  using Mv = typename L::Move;
  using V3 = law::LaneVec<L, 3>;
  constexpr int W = L::width;
  static_assert(sizeof(ElementSum<3>) == 12 * sizeof(double) &&
                offsetof(ElementSum<3>, dashpot_force) == 24 &&
                offsetof(ElementSum<3>, moment) == 48 &&
                offsetof(ElementSum<3>, dashpot_moment) == 72);
  const L half(in.half), dt(in.dt);
  const V3 g(L(in.g[0]), L(in.g[1]), L(in.g[2]));
  L step2(in.step2), disp2(in.disp2);
  double closing = in.closing, lost = in.lost;
  for (; k < end; k += W) {
    double* sum = reinterpret_cast<double*>(in.sum + k);
    // The sums, each element's 12 doubles as lanes: force, dashpot force, moment, dashpot
    // moment.
    L s[12];
    for (int r = 0; r < 3; ++r) {
      double* rows[W];
      for (int m = 0; m < W; ++m) rows[m] = sum + 12 * m + 4 * r;
      L part[4];
      Mv::load_records4(rows, part);
      for (int c = 0; c < 4; ++c) s[4 * r + c] = part[c];
    }
    const V3 force(s[0], s[1], s[2]), dashpot_force(s[3], s[4], s[5]);
    const V3 moment(s[6], s[7], s[8]), dashpot_moment(s[9], s[10], s[11]);
    const auto inc = law::increments<L, 3>(force, moment, Mv::load(in.inv_mass + k),
                                           Mv::load(in.inv_inertia + k), g, half);
    V3 v = Mv::vectors3(in.v + 3 * k), w = Mv::vectors3(in.omega + 3 * k);
    alignas(64) double closed[W], opened[W];
    if constexpr (Close)
      Mv::store(closed,
                law::kick<L, 3>(v, w, inc, dashpot_force, dashpot_moment, half, in.dashpots));
    Mv::store(opened, law::kick<L, 3>(v, w, inc, dashpot_force, dashpot_moment, half, in.dashpots));
    // The orientations, Eigen's coefficient order (x, y, z, w).
    double* rot = in.rotation + 4 * k;
    double* qrows[W];
    for (int m = 0; m < W; ++m) qrows[m] = rot + 4 * m;
    L qc[4];
    Mv::load_records4(qrows, qc);
    law::LaneQuat<L> q(qc[3], qc[0], qc[1], qc[2]);
    V3 x = Mv::vectors3(in.x + 3 * k);
    L group_step2 = step2, group_disp2 = disp2;
    if (!all(law::drift<L, 3>(x, q, v, w, Mv::vectors3(in.x_at_build + 3 * k), dt, group_step2,
                              group_disp2)))
      break;  // a turn beyond the series: this group to the scalar pass, untouched
    step2 = group_step2, disp2 = group_disp2;
    // Stores, and the sums zeroed for the coming force evaluation.
    Mv::put_vectors3(in.v + 3 * k, v);
    Mv::put_vectors3(in.omega + 3 * k, w);
    Mv::put_vectors3(in.x + 3 * k, x);
    typename Mv::Row4 qr[W];
    Mv::records4(q.x(), q.y(), q.z(), q.w(), qr);
    for (int m = 0; m < W; ++m) Mv::put(rot + 4 * m, qr[m]);
    for (int m = 0; m < 12; ++m) Mv::store(sum + W * m, L(0.0));  // 12 W doubles
    for (int m = 0; m < W; ++m) {
      if constexpr (Close) closing += closed[m];
      lost += opened[m];
    }
  }
  in.step2 = Mv::max_of(step2, in.step2);
  in.disp2 = Mv::max_of(disp2, in.disp2);
  in.closing = closing, in.lost = lost;
  return k;
}

// The pass for the run's flags, on lane type L (each unit's entry point calls it).
template <class L>
std::size_t open_elements_3d_on(std::size_t k, std::size_t end, ElementPass3& pass) {
  return pass.close ? element_loop_3d<L, true>(k, end, pass)
                    : element_loop_3d<L, false>(k, end, pass);
}

}  // namespace
}  // namespace edem::simd
