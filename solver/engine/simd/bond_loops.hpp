// The 2-D bond loop on lanes (L: a lane type, L::width springs at once): it gathers each
// lane's spring, runs the pore-spring's springs and its break screen (pore_spring_2d.hpp)
// on the lanes, and adds the forces lane by lane in spring order, as the scalar short
// kernel (Simulation::pore_springs) adds them. A group with a broken spring, or one whose
// line has turned beyond the turn's series (its reference moves), goes to the scalar
// kernel; a lane the short kernel may not take (a set not lean, or near a break) to the
// reference law, in spring order. No arithmetic of its own: the same bits as the scalar
// kernel. The 3-D loop (bond_loop_3d) is the same for the law between spheres
// (sphere_bond.hpp), whose springs keep no reference to move.
#pragma once

#include <cstddef>
#include <cstring>

#include "engine/simd/kernels.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"

namespace edem::simd {
namespace {

template <class L, bool Energy, bool OneSet>
void bond_loop_2d(std::size_t lo, std::size_t hi, const BondLoop<2>& in) {
  using Mv = typename L::Move;
  using P = PoreSpring<2>;
  constexpr int W = L::width;
  // The spring's doubles from n_ref on are two records of four: (n_ref, d0, li0) and
  // (k_r, rot_i0, rot_j0, turn_ref).
  constexpr std::size_t a = offsetof(P, n_ref), b = offsetof(P, k_r);
  static_assert(offsetof(P, d0) == a + 16 && offsetof(P, li0) == a + 24 && b == a + 32 &&
                offsetof(P, rot_i0) == b + 8 && offsetof(P, rot_j0) == b + 16 &&
                offsetof(P, turn_ref) == b + 24);
  using S = SumLayout<2>;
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
      double* si = sum + S::size * is[m];
      double* sj = sum + S::size * js[m];
      Mv::add(si + S::force, on[m]);
      Mv::sub(sj + S::force, on[m]);
      si[S::moment] += mi[m];
      sj[S::moment] += mj[m];
    }
  }
  if constexpr (Energy) *in.elastic_pore = elastic;
  if (end < hi) in.scalar(in.context, end, hi);
}

// The 3-D bond loop: L::width springs between spheres at once, the scalar kernel's
// operations (law::sphere_bond_springs and its screen), the forces and moments added lane
// by lane in spring order. A group with a broken spring goes to the scalar kernel, a lane
// the short kernel may not take to the reference law, in spring order.
template <class L, bool Energy, bool OneSet>
void bond_loop_3d(std::size_t lo, std::size_t hi, const BondLoop<3>& in) {
  using Mv = typename L::Move;
  using S = SumLayout<3>;
  constexpr int W = L::width;
  static_assert(S::size == 12 && S::force == 0 && S::moment == 6);
  // The springs as bytes in the baseline's layout (SpringLayout): from `rest` on, the
  // rest record and the two frames (x, y, z, w) are records of four doubles, as is a
  // rotation.
  const SpringLayout at = in.layout;
  unsigned char* springs = reinterpret_cast<unsigned char*>(in.springs);
  const double* x = in.x;
  double* rotation = const_cast<double*>(in.rotation);  // read only
  double* sum = reinterpret_cast<double*>(in.sum);
  const double* c0 = reinterpret_cast<const double*>(in.coefs);
  auto coef = law::gather_fields<L, law::BondCoef<L>>([c0](std::size_t k) { return L(c0[k]); });
  double elastic = Energy ? *in.elastic_pore : 0.0;
  // A callback adds to the tally itself: hand it the running sum and take it back.
  auto call = [&](auto&& f) {
    if constexpr (Energy) *in.elastic_pore = elastic;
    f();
    if constexpr (Energy) elastic = *in.elastic_pore;
  };
  const std::size_t end = lo + (hi - lo) / W * W;
  for (std::size_t k = lo; k < end; k += W) {
    unsigned char* sp = springs + k * at.size;
    for (std::size_t c = 0; c < (W * at.size + 63) / 64; ++c)
      __builtin_prefetch(sp + 2 * W * at.size + 64 * c, 0);
    SpringHead head[W];
    bool intact = true;
    for (int m = 0; m < W; ++m) {
      std::memcpy(&head[m], sp + m * at.size, sizeof(SpringHead));
      intact &= head[m].intact;
    }
    if (!intact) {
      call([&] { in.scalar(in.context, k, k + W); });  // a broken spring among them
      continue;
    }
    int is[W], js[W];
    double *rest[W], *fi[W], *fj[W], *qi[W], *qj[W];
    for (int m = 0; m < W; ++m) {
      unsigned char* p = sp + m * at.size;
      is[m] = head[m].i, js[m] = head[m].j;
      rest[m] = reinterpret_cast<double*>(p + at.rest);
      fi[m] = reinterpret_cast<double*>(p + at.frame_i);
      fj[m] = reinterpret_cast<double*>(p + at.frame_j);
      qi[m] = rotation + 4 * is[m], qj[m] = rotation + 4 * js[m];
    }
    if constexpr (!OneSet) {
      const double* p[W];
      for (int m = 0; m < W; ++m) p[m] = reinterpret_cast<const double*>(in.coefs + head[m].set);
      coef = law::gather_fields<L, law::BondCoef<L>>(
          [&p](std::size_t f) { return Mv::gather_field(p, f); });
    }
    const law::LaneVec<L, 3> dx = Mv::template row_differences<3>(x, is, js);
    L r[4], ei[4], ej[4], ri[4], rj[4];
    Mv::load_records4(rest, r);
    Mv::load_records4(fi, ei);
    Mv::load_records4(fj, ej);
    Mv::load_records4(qi, ri);
    Mv::load_records4(qj, rj);
    const law::SphereBondRest<L> s{
        r[0], r[1], r[2], r[3], {ei[0], ei[1], ei[2], ei[3]}, {ej[0], ej[1], ej[2], ej[3]}};
    const auto f = law::sphere_bond_springs<L>(coef, s, dx, {ri[0], ri[1], ri[2], ri[3]},
                                               {rj[0], rj[1], rj[2], rj[3]});
    int take = bits(law::sphere_bond_clear<L>(coef, r[0], f));  // lanes the short law takes
    if constexpr (!OneSet)
      for (int m = 0; m < W; ++m) take &= in.lean[head[m].set] ? ~0 : ~(1 << m);
    // Each lane's rows of force and moment, a fourth double -0 (x + -0 is x for every x,
    // signed zeros too), so that four doubles are added where three belong; j's force is
    // added negated (x - f is x + -f).
    const L nz(-0.0);
    typename Mv::Row4 on_i[W], on_j[W], mi[W], mj[W];
    Mv::records4(f.on_i.x(), f.on_i.y(), f.on_i.z(), nz, on_i);
    Mv::records4(-f.on_i.x(), -f.on_i.y(), -f.on_i.z(), nz, on_j);
    Mv::records4(f.moment_i.x(), f.moment_i.y(), f.moment_i.z(), nz, mi);
    Mv::records4(f.moment_j.x(), f.moment_j.y(), f.moment_j.z(), nz, mj);
    alignas(64) double e[W];
    if constexpr (Energy) Mv::store(e, f.elastic);
    // The scatter, a lane at a time in spring order (as the scalar loop adds them).
    for (int m = 0; m < W; ++m) {
      if (!(take >> m & 1)) {
        call([&] { in.reference(in.context, k + m, 0.0); });
        continue;
      }
      if constexpr (Energy) elastic += e[m];
      double* si = sum + S::size * is[m];
      double* sj = sum + S::size * js[m];
      Mv::add(si + S::force, on_i[m]);
      Mv::add(sj + S::force, on_j[m]);
      Mv::add(si + S::moment, mi[m]);
      Mv::add(sj + S::moment, mj[m]);
    }
  }
  if constexpr (Energy) *in.elastic_pore = elastic;
  if (end < hi) in.scalar(in.context, end, hi);
}

// The 3-D bond loop for the run's flags, on lane type L (each unit's entry point calls it).
template <class L>
void pore_springs_3d_on(std::size_t lo, std::size_t hi, const BondLoop<3>& loop) {
  if (loop.energy)
    loop.one_set ? bond_loop_3d<L, true, true>(lo, hi, loop)
                 : bond_loop_3d<L, true, false>(lo, hi, loop);
  else
    loop.one_set ? bond_loop_3d<L, false, true>(lo, hi, loop)
                 : bond_loop_3d<L, false, false>(lo, hi, loop);
}

}  // namespace
}  // namespace edem::simd
