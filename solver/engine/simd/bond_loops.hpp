// The 2-D bond loop on lanes (L: a lane type, L::width springs at once): it gathers each
// lane's spring, runs the pore-spring's springs and its break screen (pore_spring_2d.hpp)
// on the lanes, and adds the forces lane by lane in spring order, as the scalar short
// kernel (Simulation::pore_springs) adds them. A group with a broken spring, or one whose
// line has turned beyond the turn's series (its reference moves), goes to the scalar
// kernel; a lane the short kernel may not take (a set not lean, or near a break) to the
// reference law, in spring order. No arithmetic of its own: the same bits as the scalar
// kernel.
#pragma once

#include <cstddef>

#include "engine/simd/kernels.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"

namespace edem::simd {
namespace {

template <class L, bool Energy, bool OneSet>
void bond_loop_2d(std::size_t lo, std::size_t hi, const BondLoop& in) {
  using Mv = typename L::Move;
  using P = PoreSpring<2>;
  constexpr int W = L::width;
  // The spring's doubles from n_ref on are two records of four: (n_ref, d0, li0) and
  // (k_r, rot_i0, rot_j0, turn_ref).
  constexpr std::size_t a = offsetof(P, n_ref), b = offsetof(P, k_r);
  static_assert(offsetof(P, d0) == a + 16 && offsetof(P, li0) == a + 24 && b == a + 32 &&
                offsetof(P, rot_i0) == b + 8 && offsetof(P, rot_j0) == b + 16 &&
                offsetof(P, turn_ref) == b + 24);
  static_assert(offsetof(ElementSum<2>, dashpot_force) == offsetof(ElementSum<2>, force) + 16);
  constexpr std::size_t size = sizeof(ElementSum<2>) / sizeof(double);
  constexpr std::size_t force = offsetof(ElementSum<2>, force) / sizeof(double);
  constexpr std::size_t moment = offsetof(ElementSum<2>, moment) / sizeof(double);
  const double* x = in.x;
  const double* rotation = in.rotation;
  double* sum = reinterpret_cast<double*>(in.sum);
  const double* c0 = reinterpret_cast<const double*>(in.coefs);
  auto coef = law::gather_fields<L, law::BondCoef<L>>([c0](std::size_t k) { return L(c0[k]); });
  double elastic = Energy ? *in.elastic_pore : 0.0;
  // A callback adds to the tally itself: hand it the running sum and take it back.
  auto scalar = [&](std::size_t from, std::size_t to) {
    if constexpr (Energy) *in.elastic_pore = elastic;
    in.scalar(in.context, from, to);
    if constexpr (Energy) elastic = *in.elastic_pore;
  };
  const std::size_t end = lo + (hi - lo) / W * W;
  for (std::size_t k = lo; k < end; k += W) {
    P* sp = in.springs + k;
    // Read in order: ask for the springs ahead, as the scalar loop does.
    for (std::size_t c = 0; c < (W * sizeof(P) + 63) / 64; ++c)
      __builtin_prefetch(reinterpret_cast<const char*>(sp + 16) + 64 * c, 0);
    bool intact = true;
    for (int m = 0; m < W; ++m) intact &= sp[m].intact;
    if (!intact) {
      scalar(k, k + W);  // a broken spring among them
      continue;
    }
    int is[W], js[W];
    double *ra[W], *rb[W];
    for (int m = 0; m < W; ++m) {
      is[m] = sp[m].i, js[m] = sp[m].j;
      ra[m] = reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(sp + m) + a);
      rb[m] = reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(sp + m) + b);
    }
    const law::LaneVec<L, 2> dx = Mv::template row_differences<2>(x, is, js);
    const auto line = law::line_of<L, 2>(dx, law::dot(dx, dx));
    L ref[4], rest4[4];
    Mv::load_records4(ra, ref);
    Mv::load_records4(rb, rest4);
    const auto step = law::turn_step<L>(law::LaneVec<L, 2>(ref[0], ref[1]), line.n);
    if (!all(step.series)) {
      scalar(k, k + W);  // a reference to move
      continue;
    }
    const L turn = rest4[3] + step.angle;
    if constexpr (!OneSet) {
      const double* p[W];
      for (int m = 0; m < W; ++m) p[m] = reinterpret_cast<const double*>(in.coefs + sp[m].set);
      coef = law::gather_fields<L, law::BondCoef<L>>(
          [&p](std::size_t f) { return Mv::gather_field(p, f); });
    }
    const law::BondRest<L> rest{ref[2], ref[3], rest4[0], rest4[1], rest4[2]};
    const auto f = law::bond_springs<L>(coef, rest, line.d, line.n, turn, Mv::gather(rotation, is),
                                        Mv::gather(rotation, js));
    int take = bits(law::clear_of_breaks<L>(coef, rest, f, line.d));  // lanes the short law takes
    if constexpr (!OneSet)
      for (int m = 0; m < W; ++m) take &= in.lean[sp[m].set] ? ~0 : ~(1 << m);
    alignas(64) double mi[W], mj[W], e[W], turns[W];
    Mv::store(mi, f.moment_i);
    Mv::store(mj, f.moment_j);
    if constexpr (Energy) Mv::store(e, f.elastic);
    typename Mv::Row2 on[W];  // on_i, a lane each
    Mv::records2(f.on_i.x(), f.on_i.y(), on);
    // The scatter, a lane at a time in spring order (as the scalar loop adds them).
    for (int m = 0; m < W; ++m) {
      if (!(take >> m & 1)) {
        if constexpr (Energy) *in.elastic_pore = elastic;
        Mv::store(turns, turn);
        in.reference(in.context, k + m, turns[m]);
        if constexpr (Energy) elastic = *in.elastic_pore;
        continue;
      }
      if constexpr (Energy) elastic += e[m];
      double* si = sum + size * is[m];
      double* sj = sum + size * js[m];
      Mv::add(si + force, on[m]);
      Mv::sub(sj + force, on[m]);
      si[moment] += mi[m];
      sj[moment] += mj[m];
    }
  }
  if constexpr (Energy) *in.elastic_pore = elastic;
  if (end < hi) in.scalar(in.context, end, hi);
}

}  // namespace
}  // namespace edem::simd
