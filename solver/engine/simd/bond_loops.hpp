// The bond loops, over a lane type L (kWidth<L> springs at once; double is the lane of
// one, the baseline's loop): each gathers its lanes' springs, runs the pore-spring's
// springs and its break screen (pore_spring_2d.hpp; between spheres sphere_bond.hpp) on
// the lanes, and adds the forces lane by lane in spring order. What the lanes do not take
// stops the loop, which returns where and why (BondStop) to its caller (Bonds::forces,
// in the baseline), who goes on in spring order: a spring the short law may not take (a
// set not lean, or near a break) through the reference law; on lanes of more than one, a
// group with a broken spring, a 2-D group whose line has turned beyond the turn's series
// (its reference moves), or the last group of fewer, on the lane of one. No arithmetic of
// its own: the same bits on every lane width.
#pragma once

#include <cstddef>
#include <cstring>

#include "engine/simd/kernels.hpp"
#include "engine/simd/lanes_scalar.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"

namespace edem::simd {
namespace {

template <class L, bool Energy, bool OneSet>
BondStop bond_loop_2d(std::size_t lo, std::size_t hi, const BondLoop<2>& in) {
  using Mv = MoveOf<L>;
  using P = PoreSpring<2>;
  constexpr int W = kWidth<L>;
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
  // The caller adds to the tally itself: the running sum is handed back at a stop.
  auto stop = [&](std::size_t at, BondStop::Kind kind, double turn = 0.0) {
    if constexpr (Energy) *in.elastic_pore = elastic;
    return BondStop{at, kind == BondStop::Group ? static_cast<std::size_t>(W) : 1, turn, kind};
  };
  const std::size_t end = lo + (hi - lo) / W * W;
  for (std::size_t k = lo; k < end; k += W) {
    P* sp = in.springs + k;
    // Read in order: ask for the springs ahead (the hardware prefetcher alone leaves the
    // loop waiting on them from 1e5 elements).
    for (std::size_t c = 0; c < (W * sizeof(P) + 63) / 64; ++c)
      __builtin_prefetch(reinterpret_cast<const char*>(sp + 16) + 64 * c, 0);
    bool intact = true;
    for (int m = 0; m < W; ++m) intact &= sp[m].intact;
    if (!intact) {
      if constexpr (W == 1) continue;
      return stop(k, BondStop::Group);  // a broken spring among them
    }
    if constexpr (W > 1 && !OneSet) {
      // A spring of a set the short law never takes (damped, or with the bending
      // criterion) among them: the group goes to the lane of one, which sends each such
      // spring to the reference law before its springs are computed (a stop at each such
      // lane here cost a whole group's law per spring: 941 against 578 M instructions in
      // Bonds::forces on fig4_3d with its set damped, 0.01 s).
      bool lean = true;
      for (int m = 0; m < W; ++m) lean &= in.lean[sp[m].set] != 0;
      if (!lean) return stop(k, BondStop::Group);
    }
    int is[W], js[W];
    double *ra[W], *rb[W];
    for (int m = 0; m < W; ++m) {
      is[m] = sp[m].i, js[m] = sp[m].j;
      ra[m] = reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(sp + m) + a);
      rb[m] = reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(sp + m) + b);
    }
    const law::V<L, 2> dx = Mv::template row_differences<2>(x, is, js);
    const auto line = law::line_of<L, 2>(dx, law::dot(dx, dx));
    L ref[4], rest4[4];
    L turn;
    if constexpr (W == 1) {
      // The turn, its reference moved on first where the line has left the series' range.
      turn = advance_turn(sp[0], line.n);
      if (!OneSet && !in.lean[sp[0].set]) return stop(k, BondStop::Reference, turn);
    }
    Mv::load_records4(ra, ref);
    Mv::load_records4(rb, rest4);
    if constexpr (W > 1) {
      const auto step = law::turn_step<L>(law::V<L, 2>(ref[0], ref[1]), line.n);
      if (!all(step.series)) return stop(k, BondStop::Group);  // a reference to move
      turn = rest4[3] + step.angle;
    }
    if constexpr (!OneSet) {
      const double* p[W];
      for (int m = 0; m < W; ++m) p[m] = reinterpret_cast<const double*>(in.coefs + sp[m].set);
      coef = law::gather_fields<L, law::BondCoef<L>>(
          [&p](std::size_t f) { return Mv::gather_field(p, f); });
    }
    const law::BondRest<L> rest{ref[2], ref[3], rest4[0], rest4[1], rest4[2]};
    const auto f = law::bond_springs<L>(coef, rest, line.d, line.n, turn, Mv::gather(rotation, is),
                                        Mv::gather(rotation, js));
    const int take = bits(law::clear_of_breaks<L>(coef, rest, f, line.d));  // lanes it takes
    alignas(64) double mi[W], mj[W], e[W], turns[W];
    Mv::store(mi, f.moment_i);
    Mv::store(mj, f.moment_j);
    if constexpr (Energy) Mv::store(e, f.elastic);
    typename Mv::Row2 on[W];  // on_i, a lane each
    Mv::records2(f.on_i.x(), f.on_i.y(), on);
    // The scatter, a lane at a time in spring order (as the scalar loop adds them).
    for (int m = 0; m < W; ++m) {
      if (!(take >> m & 1)) {
        Mv::store(turns, turn);
        return stop(k + m, BondStop::Reference, turns[m]);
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
  if (end < hi) return {end, hi - end, 0.0, BondStop::Group};  // fewer than W
  return {hi, 0, 0.0, BondStop::Done};
}

// The 3-D bond loop: the same for springs between spheres (law::sphere_bond_springs and
// its screen), whose springs keep no reference to move.
template <class L, bool Energy, bool OneSet>
BondStop bond_loop_3d(std::size_t lo, std::size_t hi, const BondLoop<3>& in) {
  using Mv = MoveOf<L>;
  using S = SumLayout<3>;
  constexpr int W = kWidth<L>;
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
  auto stop = [&](std::size_t at, BondStop::Kind kind) {  // as in the 2-D loop
    if constexpr (Energy) *in.elastic_pore = elastic;
    return BondStop{at, kind == BondStop::Group ? static_cast<std::size_t>(W) : 1, 0.0, kind};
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
      if constexpr (W == 1) continue;
      return stop(k, BondStop::Group);  // a broken spring among them
    }
    if constexpr (!OneSet) {  // a set the short law never takes: as in the 2-D loop
      bool lean = true;
      for (int m = 0; m < W; ++m) lean &= in.lean[head[m].set] != 0;
      if (!lean) return stop(k, W == 1 ? BondStop::Reference : BondStop::Group);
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
    const law::V<L, 3> dx = Mv::template row_differences<3>(x, is, js);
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
    const int take = bits(law::sphere_bond_clear<L>(coef, r[0], f));  // lanes it takes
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
      if (!(take >> m & 1)) return stop(k + m, BondStop::Reference);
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
  if (end < hi) return {end, hi - end, 0.0, BondStop::Group};  // fewer than W
  return {hi, 0, 0.0, BondStop::Done};
}

// The bond loop for the run's flags, on lane type L (each unit's entry points call it).
template <class L, int D>
BondStop pore_springs_on(std::size_t lo, std::size_t hi, const BondLoop<D>& loop) {
  auto run = [&]<bool Energy, bool OneSet>() {
    if constexpr (D == 2)
      return bond_loop_2d<L, Energy, OneSet>(lo, hi, loop);
    else
      return bond_loop_3d<L, Energy, OneSet>(lo, hi, loop);
  };
  if (loop.energy)
    return loop.one_set ? run.template operator()<true, true>()
                        : run.template operator()<true, false>();
  return loop.one_set ? run.template operator()<false, true>()
                      : run.template operator()<false, false>();
}

}  // namespace
}  // namespace edem::simd
