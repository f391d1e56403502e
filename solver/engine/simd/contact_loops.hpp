// The contact loops on lanes (L: a lane type, engine/simd/lanes_*.hpp, L::width pairs at
// once): they gather each lane's pair, run the contact law (element_spring.hpp) and the
// pair frame on the lanes, and add the results into the sums lane by lane in entry
// order, as the scalar loops (ContactsOf::contacts_2d, contacts_3d) add them. They hold no
// arithmetic of their own: what they compute is the laws', in the laws' operation order,
// so the bits are the scalar loops'. Included by a unit compiled for L's instructions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "engine/simd/kernels.hpp"
#include "model/laws/contact/element_spring.hpp"

namespace edem::simd {
namespace {

// The contact law's coefficients a lane each: the one law's in every lane, or each
// lane's pair's (laws[material[i] x n + material[j]]).
template <class L, int D>
[[gnu::always_inline]] inline ElementSpring::Coef<L> one_law(const ContactInputs<D>& in) {
  const double* c = reinterpret_cast<const double*>(in.laws);
  return law::gather_fields<L, ElementSpring::Coef<L>>([c](std::size_t k) { return L(c[k]); });
}
template <class L, int D>
[[gnu::always_inline]] inline ElementSpring::Coef<L> lane_laws(const ContactInputs<D>& in,
                                                               const int* is, const int* js) {
  const double* p[L::width];
  for (int m = 0; m < L::width; ++m)
    p[m] = reinterpret_cast<const double*>(
        in.laws + (in.material[is[m]] * in.n_materials + in.material[js[m]]));
  return law::gather_fields<L, ElementSpring::Coef<L>>(
      [&p](std::size_t k) { return L::Move::gather_field(p, k); });
}

// The contact history of W entries as lanes, and lane m of it back into entry m: field k
// of the history is double k after the entry's pair indices.
template <int D>
[[gnu::always_inline]] inline double* history_of(typename NeighborList<D>::Entry* e) {
  return reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(e) +
                                   offsetof(typename NeighborList<D>::Entry, history));
}
template <class L, int D>
[[gnu::always_inline]] inline ElementSpring::History<L, D> gather_history(double* const* h) {
  return law::gather_fields<L, ElementSpring::History<L, D>>(
      [h](std::size_t k) { return L::Move::gather_field(h, k); });
}
template <class L, int D>
[[gnu::always_inline]] inline void store_history(const ElementSpring::History<L, D>& lanes, int m,
                                                 double* h) {
  constexpr std::size_t n = sizeof(lanes) / sizeof(L);
  const L* f = reinterpret_cast<const L*>(&lanes);
  alignas(64) double v[L::width];
  for (std::size_t k = 0; k < n; ++k) {
    L::Move::store(v, f[k]);
    h[k] = v[m];
  }
}

// Element-springs at entries [lo, hi), L::width a group (the 2-D half-step scheme). A last
// group of fewer repeats its first entry in the lanes beyond, which are neither stored
// nor scattered. Lanes apart release their springs' stored energy (and history), as the
// scalar loop does, in entry order.
template <class L, bool Energy, bool OneLaw>
void contact_loop_2d(std::size_t lo, std::size_t hi, ContactLoop& in) {
  using Entry = typename NeighborList<2>::Entry;
  using S = SumLayout<2>;
  using Mv = typename L::Move;
  constexpr int W = L::width;
  static_assert(S::dashpot_force == S::force + 2 && S::dashpot_moment == S::moment + 1,
                "a lane's force and dashpot force are one row, its moments a pair");
  const double *x = in.x, *v = in.v, *omega = in.omega, *radius = in.radius;
  double* sum = reinterpret_cast<double*>(in.sum);
  const L dt(in.dt), max_overlap(in.max_overlap), deep_screen(in.deep_screen);
  const bool dashpots = in.dashpots;
  auto coef = one_law<L>(in);
  double elastic = 0, dissipated = 0;
  std::size_t deep_at = hi;
  double deep_overlap = 0;
  auto group = [&](std::size_t k, auto full) __attribute__((always_inline)) {
    const int lanes = decltype(full)::value ? W : static_cast<int>(hi - k);
    Entry* base = in.entries + k;
    __builtin_prefetch(base + 32, 0);
    int is[W], js[W];
    double* h[W];
    for (int m = 0; m < W; ++m) {
      Entry* e = base + (m < lanes ? m : 0);
      is[m] = e->i, js[m] = e->j, h[m] = history_of<2>(e);
    }
    const L ri = Mv::gather(radius, is), rj = Mv::gather(radius, js);
    const auto before = gather_history<L, 2>(h);
    const law::LaneVec<L, 2> dx = Mv::template row_differences<2>(x, is, js);
    const L reach = ri + rj;
    const L d2 = law::dot(dx, dx);
    // In contact unless d2 >= reach^2 (a NaN distance counts as in contact, as there).
    const int lane_mask = (1 << lanes) - 1;
    const int touching = bits(!(d2 >= reach * reach)) & lane_mask;
    // Lanes apart that held a spring: its stored energy released, its history cleared.
    const int held = bits(ElementSpring::holds(before)) & lane_mask & ~touching;
    auto release = [&](int lanes_held) {
      if constexpr (!OneLaw) coef = lane_laws<L>(in, is, js);
      alignas(64) double released[W];
      Mv::store(released, ElementSpring::released(coef, before));
      const auto zero = ElementSpring::History<L, 2>::zero();
      for (int m = 0; m < lanes; ++m) {
        if (!(lanes_held >> m & 1)) continue;
        dissipated += released[m];
        store_history<L, 2>(zero, m, h[m]);
      }
    };
    if (touching == 0) {
      if (held != 0) release(held);
      return;
    }
    if constexpr (!OneLaw) coef = lane_laws<L>(in, is, js);
    const law::LaneVec<L, 2> dv = Mv::template row_differences<2>(v, is, js);
    const auto g =
        law::frame_of<L, 2>(dx, d2, dv, Mv::gather(omega, is), Mv::gather(omega, js), ri, rj);
    const L overlap = reach - g.d;
    if (deep_at == hi) {
      const int deep =
          bits((overlap > deep_screen) && (overlap > max_overlap * min(ri, rj))) & touching;
      if (deep != 0) {
        const int m = __builtin_ctz(static_cast<unsigned>(deep));
        alignas(64) double o[W];
        Mv::store(o, overlap);
        deep_at = k + m, deep_overlap = o[m];
      }
    }
    auto history = before;
    const law::ContactMotion<L, 2> motion{overlap, g.vn, g.vt, g.vt, g.n};
    const auto f = ElementSpring::evaluate(coef, motion, dt, law::Whole{}, history);
    alignas(64) double ea[W], eb[W], slipped[W], mi[W], mj[W];
    Mv::store(slipped, f.slipped);
    if constexpr (Energy) Mv::store(ea, f.stored_normal), Mv::store(eb, f.stored_tangential);
    const law::LaneVec<L, 2> on = force_on_i<L, 2>(f, g.n);
    const auto turns = law::turns_at_common_point<L>(g, f.ft);
    // With dashpots, each lane's (force, dashpot force) as one row and (moment, dashpot
    // moment) as a pair: ElementSum's layout, so a side takes two adds. Without, the force
    // as a pair and the moments alone.
    typename Mv::Row4 row[W];
    typename Mv::Row2 pair[W], turn_i[W], turn_j[W];
    if (dashpots) {
      const law::LaneVec<L, 2> q = dashpot_on_i<L, 2>(f, g.n);
      const auto dash = law::turns_at_common_point<L>(g, select(f.slip, L(0.0), f.dash_t));
      Mv::records4(on.x(), on.y(), q.x(), q.y(), row);
      Mv::records2(turns.i, dash.i, turn_i);
      Mv::records2(turns.j, dash.j, turn_j);
    } else {
      Mv::records2(on.x(), on.y(), pair);
      Mv::store(mi, turns.i);
      Mv::store(mj, turns.j);
    }
    // Lane by lane in entry order, as the scalar loop adds them.
    for (int m = 0; m < lanes; ++m) {
      if (!(touching >> m & 1)) {
        if (held >> m & 1) release(1 << m);
        continue;
      }
      if constexpr (Energy) elastic += ea[m];
      dissipated += slipped[m];  // +0 while sticking: the sum's bits are unchanged
      if constexpr (Energy) elastic += eb[m];
      store_history<L, 2>(history, m, h[m]);
      double* si = sum + S::size * is[m];
      double* sj = sum + S::size * js[m];
      if (dashpots) {
        Mv::add(si + S::force, row[m]);
        Mv::add(si + S::moment, turn_i[m]);
        Mv::sub(sj + S::force, row[m]);
        Mv::add(sj + S::moment, turn_j[m]);
        continue;
      }
      Mv::add(si + S::force, pair[m]);
      Mv::sub(sj + S::force, pair[m]);
      si[S::moment] += mi[m];
      sj[S::moment] += mj[m];
    }
  };
  const std::size_t end = lo + (hi - lo) / W * W;
  for (std::size_t k = lo; k < end; k += W) group(k, std::true_type{});
  if (end < hi) group(end, std::false_type{});
  in.elastic = elastic, in.dissipated = dissipated;
  in.deep_at = deep_at, in.deep_overlap = deep_overlap;
}

// The 3-D contact law over the touching entries of one block (ContactLoop3), L::width a
// group, the last group's spare lanes a copy of its last entry (computed, not stored).
// One group's law runs without a branch into a Group; then its sums and histories are
// added lane by lane. One group at a time: two computed before either was scattered
// spilled registers, and ran 8-10 % slower on 8 lanes and 3 % on 4 (BM_Settling3D,
// BM_Settling3DLanes, 2026-12-24; it had been the same speed on 4 lanes before the
// loads and scatter were trimmed). Its instructions bound it, not its chains of square
// roots and divisions: gathers, transposes and the scatter with the rows it builds.
template <class L, bool Energy, bool OneLaw>
void contact_loop_3d(ContactLoop3& in) {
  using Entry = typename NeighborList<3>::Entry;
  using S = SumLayout<3>;
  using Mv = typename L::Move;
  constexpr int W = L::width;
  static_assert(sizeof(Entry) == 4 * sizeof(double) && S::size == 12 && S::force == 0 &&
                    S::dashpot_force == 3 && S::moment == 6 && S::dashpot_moment == 9,
                "an entry is one record of 4 doubles; a sum three");
  const double *x = in.x, *v = in.v, *omega = in.omega, *radius = in.radius;
  double* sum = reinterpret_cast<double*>(in.sum);
  const L dt(in.dt), max_overlap(in.max_overlap);
  auto coef = one_law<L>(in);
  double elastic = in.elastic, dissipated = in.dissipated;
  std::size_t deep_at = in.deep_at;
  double deep_overlap = in.deep_overlap;
  const std::size_t n = in.count;
  const auto dash_on = L(0.0) == L(in.dashpots ? 0.0 : 1.0);  // all lanes, or none
  struct Group {
    int lanes, deep;
    int is[W], js[W];
    std::size_t ks[W];
    double* ent[W];
    typename Mv::Row4 ai[W], bi[W], ci[W], bj[W], cj[W], out[W];
    alignas(64) double slipped[W], ea[W], eb[W], overlap[W];
  };
  auto compute = [&](std::size_t first, Group & r) __attribute__((always_inline)) {
    const int lanes = n - first < W ? static_cast<int>(n - first) : W;
    r.lanes = lanes;
    int* is = r.is;
    int* js = r.js;
    for (int m = 0; m < W; ++m) {
      r.ks[m] = in.touching[first + (m < lanes ? m : lanes - 1)];
      Entry* e = in.entries + r.ks[m];
      r.ent[m] = reinterpret_cast<double*>(e);
      is[m] = e->i, js[m] = e->j;
    }
    if constexpr (!OneLaw) coef = lane_laws<L>(in, is, js);
    const law::LaneVec<L, 3> dx = Mv::template row_differences<3>(x, is, js);
    const law::LaneVec<L, 3> dv = Mv::template row_differences<3>(v, is, js);
    // The entries whole: (i and j, the history); the first lane passes i and j through
    // untouched.
    L rows[4];
    Mv::load_records4(r.ent, rows);
    ElementSpring::History<L, 3> history;
    history.tangential.ft = {rows[1], rows[2], rows[3]};
    const L ri = Mv::gather(radius, is), rj = Mv::gather(radius, js);
    const L reach = ri + rj;
    const auto g = law::frame_of<L, 3>(dx, law::dot(dx, dx), dv, Mv::template rows_of<3>(omega, is),
                                       Mv::template rows_of<3>(omega, js), ri, rj);
    const L overlap = reach - g.d;
    r.deep = bits(overlap > max_overlap * min(ri, rj)) & ((1 << lanes) - 1);
    Mv::store(r.overlap, overlap);
    const law::ContactMotion<L, 3> motion{overlap, g.vn, g.vt, g.vt, g.n};
    const auto f = ElementSpring::evaluate(coef, motion, dt, law::Whole{}, history);
    Mv::store(r.slipped, f.slipped);
    if constexpr (Energy) Mv::store(r.ea, f.stored_normal), Mv::store(r.eb, f.stored_tangential);
    // On i: the force at the common point, and the dashpots' share (without dashpots
    // their sums stay zero: the kicks do not read them).
    const law::LaneVec<L, 3> o = force_on_i<L, 3>(f, g.n);
    const law::LaneVec<L, 3> q =
        select(dash_on, dashpot_on_i<L, 3>(f, g.n), law::LaneVec<L, 3>::Zero());
    const auto turn = law::turns_at_common_point<L>(g, o);
    const auto dash = law::turns_at_common_point<L>(g, q);
    // Each lane's rows of ElementSum<3> (force, dashpot force, moment, dashpot moment):
    // i adds (o, q, turn_i, dash_i), j adds (-o, -q, turn_j, dash_j); a - b is a + (-b).
    Mv::records4(o.x(), o.y(), o.z(), q.x(), r.ai);
    Mv::records4(q.y(), q.z(), turn.i.x(), turn.i.y(), r.bi);
    Mv::records4(turn.i.z(), dash.i.x(), dash.i.y(), dash.i.z(), r.ci);
    Mv::records4(-q.y(), -q.z(), turn.j.x(), turn.j.y(), r.bj);
    Mv::records4(turn.j.z(), dash.j.x(), dash.j.y(), dash.j.z(), r.cj);
    // The new histories with each entry's i and j.
    Mv::records4(rows[0], history.tangential.ft.x(), history.tangential.ft.y(),
                 history.tangential.ft.z(), r.out);
  };
  auto scatter = [&](const Group& r) __attribute__((always_inline)) {
    if (r.deep != 0 && deep_at == in.none) {
      const int m = __builtin_ctz(static_cast<unsigned>(r.deep));
      deep_at = r.ks[m], deep_overlap = r.overlap[m];
    }
    // Lane by lane in entry order, as the scalar loop adds them.
    for (int m = 0; m < r.lanes; ++m) {
      if constexpr (Energy) elastic += r.ea[m];
      dissipated += r.slipped[m];  // +0 while sticking: the sum's bits are unchanged
      if constexpr (Energy) elastic += r.eb[m];
      Mv::put(r.ent[m], r.out[m]);
      double* si = sum + S::size * r.is[m];
      double* sj = sum + S::size * r.js[m];
      Mv::add(si, r.ai[m]);
      Mv::add(si + 4, r.bi[m]);
      Mv::add(si + 8, r.ci[m]);
      Mv::sub(sj, r.ai[m]);
      Mv::add(sj + 4, r.bj[m]);
      Mv::add(sj + 8, r.cj[m]);
    }
  };
  Group a;
  for (std::size_t first = 0; first < n; first += W) {
    compute(first, a);
    scatter(a);
  }
  in.elastic = elastic, in.dissipated = dissipated;
  in.deep_at = deep_at, in.deep_overlap = deep_overlap;
}

// The 3-D screen on lanes (Screen3): the scalar screen's test, d^2 >= reach^2 for apart.
// Of the entries apart, those whose history is not all zero bits are listed for the
// caller, who releases the ones whose springs hold (the law's `holds`: |ft|^2 != 0, so
// every such spring is listed). In a packing most entries apart have no history, and
// this test reads the entries' own cache lines without moving them into lanes.
template <class L>
void screen_3d_on(Screen3& in) {
  using Entry = typename NeighborList<3>::Entry;
  using Mv = typename L::Move;
  constexpr int W = L::width;
  static_assert(sizeof(Entry) == 4 * sizeof(double) && offsetof(Entry, history) == 8,
                "an entry is one record of 4 doubles: i and j, then the history");
  const double *x = in.x, *radius = in.radius;
  std::size_t k = in.from, n = in.count, held = in.held_count;
  for (; k + W <= in.to && n + W <= in.capacity && held + W <= in.capacity; k += W) {
    const Entry* e = in.entries + k;
    int is[W], js[W];
    for (int m = 0; m < W; ++m) is[m] = e[m].i, js[m] = e[m].j;
    const L reach = Mv::gather(radius, is) + Mv::gather(radius, js);
    const law::LaneVec<L, 3> dx = Mv::template row_differences<3>(x, is, js);
    const int apart = bits(law::dot(dx, dx) >= reach * reach);
    const int with_history = Mv::nonzero_tails(reinterpret_cast<const double*>(e));
    n = Mv::append_lanes(in.touching, n, ~apart & ((1 << W) - 1), k);
    held = Mv::append_lanes(in.held, held, apart & with_history, k);
  }
  in.from = k, in.count = n, in.held_count = held;
}

// The 3-D loop for the run's flags, on lane type L (each unit's entry point calls it).
template <class L>
void contacts_3d_on(ContactLoop3& loop) {
  if (loop.energy)
    loop.one_law ? contact_loop_3d<L, true, true>(loop) : contact_loop_3d<L, true, false>(loop);
  else
    loop.one_law ? contact_loop_3d<L, false, true>(loop) : contact_loop_3d<L, false, false>(loop);
}

}  // namespace
}  // namespace edem::simd
