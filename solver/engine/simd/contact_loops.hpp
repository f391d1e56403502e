// The contact loops, written once over the lane type L (kWidth<L> pairs at once: F4 and F8,
// engine/simd/lanes_avx2.hpp and lanes_avx512.hpp, in the vector units; `double`, the lane
// of one, lanes_scalar.hpp, in the baseline unit, as the scalar loops), for every contact
// model M (element_spring.hpp): the screen, the release of a contact lost, the deep-overlap
// guard, the law, the couple and the scatter. They gather each lane's pair, run M and the
// pair frame on the lanes, and add the results into the sums lane by lane in entry order.
// They hold no arithmetic of their own: what they compute is the laws', in the laws'
// operation order, so every width gives the same bits. (The 2-D second-order scheme has
// its own loop, ContactsOf::contacts_2d: pairs apart within the time cell take part.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "engine/simd/kernels.hpp"
#include "engine/simd/lanes_scalar.hpp"
#include "model/laws/contact/element_spring.hpp"

namespace edem::simd {
namespace {

// The contact law's coefficients a lane each: the one law's in every lane, or each
// lane's pair's (laws[material[i] x n + material[j]]).
template <class L, class M, int D>
[[gnu::always_inline]] inline typename M::template Coef<L> one_law(const ContactInputs<D, M>& in) {
  const double* c = reinterpret_cast<const double*>(in.laws);
  return law::gather_fields<L, typename M::template Coef<L>>(
      [c](std::size_t k) { return L(c[k]); });
}
template <class L, class M, int D>
[[gnu::always_inline]] inline typename M::template Coef<L> lane_laws(const ContactInputs<D, M>& in,
                                                                     const int* is, const int* js) {
  const double* p[kWidth<L>];
  for (int m = 0; m < kWidth<L>; ++m)
    p[m] = reinterpret_cast<const double*>(
        in.laws + (in.material[is[m]] * in.n_materials + in.material[js[m]]));
  return law::gather_fields<L, typename M::template Coef<L>>(
      [&p](std::size_t k) { return MoveOf<L>::gather_field(p, k); });
}

// The contact history of W entries as lanes: field k of the history is double k after
// the entry's pair indices.
template <class Entry>
[[gnu::always_inline]] inline double* history_of(Entry* e) {
  return reinterpret_cast<double*>(reinterpret_cast<unsigned char*>(e) + offsetof(Entry, history));
}
template <class L, class H>
[[gnu::always_inline]] inline H gather_history(double* const* h) {
  if constexpr (kWidth<L> == 1)
    return *reinterpret_cast<const H*>(h[0]);  // the entry's own history
  else
    return law::gather_fields<L, H>([h](std::size_t k) { return MoveOf<L>::gather_field(h, k); });
}
// A lane struct's fields (a history, a ledger term's lanes) stored once, to be read lane
// by lane: put(m, h) writes lane m's fields to h.
template <class L, class S>
struct LaneFields {
  static constexpr std::size_t n = sizeof(S) / sizeof(L);
  alignas(64) double v[n == 0 ? 1 : n][kWidth<L>];
  [[gnu::always_inline]] void store(const S& lanes) {
    const L* f = reinterpret_cast<const L*>(&lanes);
    for (std::size_t k = 0; k < n; ++k) MoveOf<L>::store(v[k], f[k]);
  }
  [[gnu::always_inline]] void put(int m, double* h) const {
    for (std::size_t k = 0; k < n; ++k) h[k] = v[k][m];
  }
};
template <class H>
[[gnu::always_inline]] inline void clear_history(double* h) {
  for (std::size_t k = 0; k < sizeof(H) / sizeof(double); ++k) h[k] = 0.0;
}

// The spins, R*, m* and rolling inertia of each lane's pair, for a model with kinematics.
template <class L, class M, int D>
[[gnu::always_inline]] inline void fill_kinematics(law::ContactMotion<L, D>& motion,
                                                   const ContactInputs<D, M>& in, const int* is,
                                                   const int* js, const law::Tan<L, D>& wi,
                                                   const law::Tan<L, D>& wj, const L& ri,
                                                   const L& rj) {
  using Mv = MoveOf<L>;
  if constexpr (M::kinematics)
    fill_pair_kinematics<L, D>(motion, wi, wj, ri, rj, Mv::gather(in.inv_mass, is),
                               Mv::gather(in.inv_mass, js), Mv::gather(in.inv_inertia, is),
                               Mv::gather(in.inv_inertia, js));
}

// A model's couple terms of a group, stored for the lane-by-lane pass (models with
// couples): the couple on i and its dashpots' share as rows of ElementSum (2-D: the
// moment and the dashpot moment as one pair; 3-D: moment x, y, z and dashpot moment x,
// then dashpot moment y, z), and the ledger's couple terms.
template <class L, int D, bool Couples>
struct CoupleLanes {
  template <class F>
  void store(const F&, bool) {}
};
template <class L, int D>
struct CoupleLanes<L, D, true> {
  using Mv = MoveOf<L>;
  typename Mv::Row4 wide[kWidth<L>];
  typename Mv::Row2 pair[kWidth<L>];
  alignas(64) double stored[kWidth<L>], slipped[kWidth<L>], rolling[kWidth<L>], twisting[kWidth<L>];
  alignas(64) double moment[kWidth<L>];  // 2-D: the couple alone (without dashpots)
  template <class F>
  [[gnu::always_inline]] void store(const F& f, bool dashpots) {
    Mv::store(stored, f.stored_couple), Mv::store(slipped, f.couple_slipped);
    Mv::store(rolling, f.rolling_lost), Mv::store(twisting, f.twisting_lost);
    if constexpr (D == 2) {
      Mv::records2(f.couple, f.dash_couple, pair);
      Mv::store(moment, f.couple);
    } else {
      const auto dash = select(L(dashpots ? 0.0 : 1.0) == L(0.0), f.dash_couple,
                               law::V<L, 3>(law::V<L, 3>::Zero()));
      Mv::records4(f.couple.x(), f.couple.y(), f.couple.z(), dash.x(), wide);
      Mv::records2(dash.y(), dash.z(), pair);
    }
  }
  // Lane m's couple onto the sums of i (si) and j (sj), after its force's turns (2-D: with
  // the dashpots' share when `Dash`; 3-D always, zero without dashpots).
  template <class S, bool Dash = true>
  [[gnu::always_inline]] void scatter(int m, double* si, double* sj) const {
    if constexpr (D == 2) {
      if constexpr (Dash) {
        Mv::add(si + S::moment, pair[m]);
        Mv::sub(sj + S::moment, pair[m]);
      } else {
        si[S::moment] += moment[m];
        sj[S::moment] -= moment[m];
      }
    } else {
      Mv::add(si + S::moment, wide[m]);
      Mv::add(si + S::dashpot_moment + 1, pair[m]);
      Mv::sub(sj + S::moment, wide[m]);
      Mv::sub(sj + S::dashpot_moment + 1, pair[m]);
    }
  }
  // Lane m's ledger terms, in book()'s order after the tangential spring's.
  template <bool Energy>
  [[gnu::always_inline]] void book(int m, double& elastic, double& dissipated,
                                   CoupleLoss& couples) const {
    if constexpr (Energy) elastic += stored[m];
    dissipated += slipped[m];
    couples.rolling += rolling[m], couples.twisting += twisting[m];
  }
};

// A history where m holds, zero elsewhere.
template <class L, class H>
[[gnu::always_inline]] inline H history_where(const law::Mask<L>& m, const H& h) {
  if constexpr (kWidth<L> == 1) {
    return m ? h : H::zero();
  } else {
    const L* f = reinterpret_cast<const L*>(&h);
    return law::gather_fields<L, H>([&](std::size_t k) { return select(m, f[k], L(0.0)); });
  }
}

// Element-springs at entries [lo, hi), L::width a group (2-D). A last group of fewer
// repeats its first entry in the lanes beyond, which are neither stored nor scattered.
// Lanes apart release their springs' stored energy (and history), in entry order. In the
// second-order scheme (`SecondOrder`, eq. 3's dashpots at the full step) each dashpot is
// weighted by the part of the step's time cell its contact spans (step_fractions), the
// tangential spring's first increment by the part of the step, and a pair apart by less
// than the gap screen but in contact within the cell has its dashpots' share of it (its
// law at zero overlap and no history).
template <class L, class M, bool Energy, bool SecondOrder>
void contact_loop_2d(std::size_t lo, std::size_t hi, ContactLoop<M>& in) {
  using Entry = typename ContactInputs<2, M>::Entry;
  using History = typename M::template History<L, 2>;
  using HistoryD = typename M::template History<double, 2>;
  using S = SumLayout<2>;
  using Mv = MoveOf<L>;
  constexpr int W = kWidth<L>;
  static_assert(S::dashpot_force == S::force + 2 && S::dashpot_moment == S::moment + 1,
                "a lane's force and dashpot force are one row, its moments a pair");
  const double *x = in.x, *v = in.v, *omega = in.omega, *radius = in.radius;
  double* sum = reinterpret_cast<double*>(in.sum);
  const L dt(in.dt), max_overlap(in.max_overlap), deep_screen(in.deep_screen);
  const bool dashpots = in.dashpots;
  // Pairs apart by less than this may come into contact within the step's time cell.
  const L reach_screen(SecondOrder ? in.gap_screen : 0.0);
  // One parameter set (the common case): its coefficients once, in every lane; else each
  // group gathers its lanes' (a branch the whole run takes one way).
  const bool one = in.one_law;
  auto coef = one_law<L>(in);
  double elastic = 0, dissipated = 0;
  CoupleLoss couples;
  std::size_t deep_at = hi;
  double deep_overlap = 0;
  auto group = [&](std::size_t k, auto full) __attribute__((always_inline)) {
    const int lanes = decltype(full)::value ? W : static_cast<int>(hi - k);
    Entry* base = in.entries + k;
    if constexpr (W > 1) __builtin_prefetch(base + 32, 0);
    int is[W], js[W];
    double* h[W];
    for (int m = 0; m < W; ++m) {
      Entry* e = base + (m < lanes ? m : 0);
      is[m] = e->i, js[m] = e->j, h[m] = history_of(e);
    }
    const L ri = Mv::gather(radius, is), rj = Mv::gather(radius, js);
    const auto before = gather_history<L, History>(h);
    const law::V<L, 2> dx = Mv::template row_differences<2>(x, is, js);
    const L reach = ri + rj;
    const L d2 = law::dot(dx, dx);
    // In contact unless d2 >= reach^2 (a NaN distance counts as in contact, as there).
    const int lane_mask = (1 << lanes) - 1;
    const auto touch = !(d2 >= reach * reach);
    const int touching = bits(touch) & lane_mask;
    // Second-order: lanes apart that may touch within the time cell (those whose cell
    // fraction is 0 dropped below).
    int near = 0;
    if constexpr (SecondOrder) {
      const L outer = reach + reach_screen;
      if (dashpots) near = bits(!(d2 >= outer * outer)) & lane_mask & ~touching;
    }
    // Lanes apart that held a spring: its stored energy released, its history cleared
    // (release_if_held<M, D>'s sums, lane by lane).
    const int held = bits(M::holds(before)) & lane_mask & ~touching;
    auto release = [&](int lanes_held) {
      if (!one) coef = lane_laws<L>(in, is, js);
      alignas(64) double released[W], rolling[W], twisting[W];
      Mv::store(released, M::released(coef, before));
      if constexpr (M::couples) {
        const auto [r, t] = M::template released_couples<L, 2>(before);
        Mv::store(rolling, r), Mv::store(twisting, t);
      }
      for (int m = 0; m < lanes; ++m) {
        if (!(lanes_held >> m & 1)) continue;
        dissipated += released[m];
        if constexpr (M::couples) couples.rolling += rolling[m], couples.twisting += twisting[m];
        clear_history<HistoryD>(h[m]);
      }
    };
    if (touching == 0 && near == 0) {
      if (held != 0) release(held);
      return;
    }
    if (!one) coef = lane_laws<L>(in, is, js);
    const law::V<L, 2> dv = Mv::template row_differences<2>(v, is, js);
    const L wi = Mv::gather(omega, is), wj = Mv::gather(omega, js);
    const auto g = law::frame_of<L, 2>(dx, d2, dv, wi, wj, ri, rj);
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
    History history = before;
    law::ContactForce<L, 2> f;
    if constexpr (SecondOrder) {
      // The dashpots at the full-step velocities; the springs at the half-step ones.
      auto full = g;
      const law::V<L, 2> dvf = Mv::template row_differences<2>(in.v_full, is, js);
      const L wfi = Mv::gather(in.omega_full, is), wfj = Mv::gather(in.omega_full, js);
      law::relative_velocity(full, dvf, wfi, wfj);
      // The onset within the step from the full-step normal velocity too: its O(dt^2)
      // difference from the half-step one moves only a first increment, by O(dt^3).
      const auto fr = step_fractions<L>(overlap, full.vn, full.vn, dt);
      near &= bits(fr.cell_ != L(0.0));
      law::ContactMotion<L, 2> motion{select(touch, overlap, L(0.0)), full.vn, full.vt,
                                      select(touch, g.vt, L(0.0)), g.n};
      fill_kinematics<L>(motion, in, is, js, wfi, wfj, ri, rj);
      if constexpr (M::kinematics)  // the springs grow at the half-step spins
        motion.w_spring = select(touch, L(wi - wj), motion.w_spring);
      history = history_where<L>(touch, before);
      const law::Fractions<L> w{fr.cell_, select(touch, fr.step_, L(0.0))};
      f = M::evaluate(coef, motion, dt, w, history);
    } else {
      law::ContactMotion<L, 2> motion{overlap, g.vn, g.vt, g.vt, g.n};
      fill_kinematics<L>(motion, in, is, js, wi, wj, ri, rj);
      f = M::evaluate(coef, motion, dt, law::Whole{}, history);
    }
    alignas(64) double ea[W], eb[W], slipped[W], mi[W], mj[W];
    Mv::store(slipped, f.slipped);
    if constexpr (Energy) Mv::store(ea, f.stored_normal), Mv::store(eb, f.stored_tangential);
    LaneFields<L, History> after;
    after.store(history);
    CoupleLanes<L, 2, M::couples> couple;
    couple.store(f, dashpots);
    const law::V<L, 2> on = force_on_i<L, 2>(f, g.n);
    const auto turns = law::turns_at_common_point<L>(g, f.ft);
    // Lane m's ledger terms and history, in entry order as the scalar loop books them
    // (book); false for a lane that takes no part (apart, its spring released).
    auto lane_terms = [&](int m) __attribute__((always_inline)) {
      const bool touches = touching >> m & 1;
      if (!touches) {
        if (held >> m & 1) release(1 << m);
        if (!(near >> m & 1)) return false;
      }
      if constexpr (Energy) elastic += ea[m];
      dissipated += slipped[m];  // +0 while sticking: the sum's bits are unchanged
      if constexpr (Energy) elastic += eb[m];
      if constexpr (M::couples) couple.template book<Energy>(m, elastic, dissipated, couples);
      if (touches) after.put(m, h[m]);
      return true;
    };
    // Each lane taking part, in entry order: add(m, lane m's sums of i and of j).
    auto each_lane = [&](auto&& add) __attribute__((always_inline)) {
      for (int m = 0; m < lanes; ++m)
        if (lane_terms(m)) add(m, sum + S::size * is[m], sum + S::size * js[m]);
    };
    if (dashpots) {
      // Each lane's (force, dashpot force) as one row and (moment, dashpot moment) as a
      // pair: ElementSum's layout, so a side takes two adds. (A pair near but apart has
      // its dashpots only: the second-order scheme with dashpots on.)
      const law::V<L, 2> q = dashpot_on_i<L, 2>(f, g.n);
      const auto dash = law::turns_at_common_point<L>(g, select(f.slip, L(0.0), f.dash_t));
      typename Mv::Row4 row[W];
      typename Mv::Row2 turn_i[W], turn_j[W];
      Mv::records4(on.x(), on.y(), q.x(), q.y(), row);
      Mv::records2(turns.i, dash.i, turn_i);
      Mv::records2(turns.j, dash.j, turn_j);
      each_lane([&](int m, double* si, double* sj) __attribute__((always_inline)) {
        Mv::add(si + S::force, row[m]);
        Mv::add(si + S::moment, turn_i[m]);
        Mv::sub(sj + S::force, row[m]);
        Mv::add(sj + S::moment, turn_j[m]);
        if constexpr (M::couples) couple.template scatter<S, true>(m, si, sj);
      });
    } else {
      // The force as a pair, the moments alone.
      typename Mv::Row2 pair[W];
      Mv::records2(on.x(), on.y(), pair);
      Mv::store(mi, turns.i);
      Mv::store(mj, turns.j);
      each_lane([&](int m, double* si, double* sj) __attribute__((always_inline)) {
        Mv::add(si + S::force, pair[m]);
        Mv::sub(sj + S::force, pair[m]);
        si[S::moment] += mi[m];
        sj[S::moment] += mj[m];
        if constexpr (M::couples) couple.template scatter<S, false>(m, si, sj);
      });
    }
  };
  const std::size_t end = lo + (hi - lo) / W * W;
  for (std::size_t k = lo; k < end; k += W) group(k, std::true_type{});
  if (end < hi) group(end, std::false_type{});
  in.elastic = elastic, in.dissipated = dissipated, in.couples = couples;
  in.deep_at = deep_at, in.deep_overlap = deep_overlap;
}

// The 3-D contact law over the touching entries of one block (ContactLoop3), L::width a
// group, the last group's spare lanes a copy of its last entry (computed, not stored).
// One group's law runs without a branch into a Group; then its sums and histories are
// added lane by lane. One group at a time: two computed before either was scattered
// spilled registers, and ran 8-10 % slower on 8 lanes and 3 % on 4 (BM_Settling3D,
// BM_Settling3DLanes, 2026-12-24; it had been the same speed on 4 lanes before the
// loads and scatter were trimmed). Its instructions bound it, not its chains of square
// roots and divisions: gathers, transposes and the scatter with the rows it builds. The
// paper's model's entry is one record of 4 doubles (i and j, the tangential spring),
// moved whole; a larger history is gathered and stored field by field.
template <class L, class M, bool Energy>
void contact_loop_3d(ContactLoop3<M>& in) {
  using Entry = typename ContactInputs<3, M>::Entry;
  using History = typename M::template History<L, 3>;
  using S = SumLayout<3>;
  using Mv = MoveOf<L>;
  constexpr int W = kWidth<L>;
  // (On the lane of one, every history is moved as it is.)
  constexpr bool kRecord = kWidth < L >> 1 && sizeof(Entry) == 4 * sizeof(double);
  static_assert(S::size == 12 && S::force == 0 && S::dashpot_force == 3 && S::moment == 6 &&
                    S::dashpot_moment == 9,
                "a sum is three records of 4 doubles");
  static_assert(!kRecord || sizeof(History) == 3 * sizeof(L), "a record's history is ft");
  const double *x = in.x, *v = in.v, *omega = in.omega, *radius = in.radius;
  double* sum = reinterpret_cast<double*>(in.sum);
  const L dt(in.dt), max_overlap(in.max_overlap);
  const bool one = in.one_law;  // as in the 2-D loop
  auto coef = one_law<L>(in);
  double elastic = in.elastic, dissipated = in.dissipated;
  CoupleLoss couples = in.couples;
  std::size_t deep_at = in.deep_at;
  double deep_overlap = in.deep_overlap;
  const std::size_t n = in.count;
  const bool dashpots = in.dashpots;
  const auto dash_on = L(0.0) == L(dashpots ? 0.0 : 1.0);  // all lanes, or none
  struct Group {
    int lanes, deep;
    int is[W], js[W];
    std::size_t ks[W];
    double* ent[W];
    typename Mv::Row4 ai[W], bi[W], ci[W], bj[W], cj[W], out[W];
    alignas(64) double slipped[W], ea[W], eb[W], overlap[W];
    [[no_unique_address]] std::conditional_t<kRecord, std::false_type, LaneFields<L, History>>
        after;
    [[no_unique_address]] CoupleLanes<L, 3, M::couples> couple;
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
    if (!one) coef = lane_laws<L>(in, is, js);
    const law::V<L, 3> dx = Mv::template row_differences<3>(x, is, js);
    const law::V<L, 3> dv = Mv::template row_differences<3>(v, is, js);
    // A record whole: (i and j, the history); the first lane passes i and j through
    // untouched.
    L rows[4];
    History copy;
    History& history =
        kWidth<L> == 1 ? *reinterpret_cast<History*>(history_of(in.entries + r.ks[0])) : copy;
    if constexpr (kRecord) {
      Mv::load_records4(r.ent, rows);
      history.tangential.ft = {rows[1], rows[2], rows[3]};
    } else {
      double* h[W];
      for (int m = 0; m < W; ++m) h[m] = history_of(in.entries + r.ks[m]);
      if constexpr (kWidth < L >> 1) history = gather_history<L, History>(h);
    }
    const L ri = Mv::gather(radius, is), rj = Mv::gather(radius, js);
    const L reach = ri + rj;
    const law::V<L, 3> wi = Mv::template rows_of<3>(omega, is);
    const law::V<L, 3> wj = Mv::template rows_of<3>(omega, js);
    const auto g = law::frame_of<L, 3>(dx, law::dot(dx, dx), dv, wi, wj, ri, rj);
    const L overlap = reach - g.d;
    r.deep = bits(overlap > max_overlap * min(ri, rj)) & ((1 << lanes) - 1);
    Mv::store(r.overlap, overlap);
    law::ContactMotion<L, 3> motion{overlap, g.vn, g.vt, g.vt, g.n};
    fill_kinematics<L>(motion, in, is, js, wi, wj, ri, rj);
    const auto f = M::evaluate(coef, motion, dt, law::Whole{}, history);
    Mv::store(r.slipped, f.slipped);
    if constexpr (Energy) Mv::store(r.ea, f.stored_normal), Mv::store(r.eb, f.stored_tangential);
    if constexpr (M::couples) r.couple.store(f, dashpots);
    // On i: the force at the common point, and the dashpots' share (without dashpots
    // their sums stay zero: the kicks do not read them).
    const law::V<L, 3> o = force_on_i<L, 3>(f, g.n);
    const law::V<L, 3> q =
        select(dash_on, dashpot_on_i<L, 3>(f, g.n), law::V<L, 3>(law::V<L, 3>::Zero()));
    const auto turn = law::turns_at_common_point<L>(g, o);
    const auto dash = law::turns_at_common_point<L>(g, q);
    // Each lane's rows of ElementSum<3> (force, dashpot force, moment, dashpot moment):
    // i adds (o, q, turn_i, dash_i), j adds (-o, -q, turn_j, dash_j); a - b is a + (-b).
    Mv::records4(o.x(), o.y(), o.z(), q.x(), r.ai);
    Mv::records4(q.y(), q.z(), turn.i.x(), turn.i.y(), r.bi);
    Mv::records4(turn.i.z(), dash.i.x(), dash.i.y(), dash.i.z(), r.ci);
    Mv::records4(-q.y(), -q.z(), turn.j.x(), turn.j.y(), r.bj);
    Mv::records4(turn.j.z(), dash.j.x(), dash.j.y(), dash.j.z(), r.cj);
    // The new histories: a record with each entry's i and j, or the fields.
    if constexpr (kRecord) {
      const auto& ft = history.tangential.ft;
      Mv::records4(rows[0], ft.x(), ft.y(), ft.z(), r.out);
    } else {
      if constexpr (kWidth < L >> 1) r.after.store(history);
    }
  };
  auto scatter = [&](const Group& r) __attribute__((always_inline)) {
    if (r.deep != 0 && deep_at == in.none) {
      const int m = __builtin_ctz(static_cast<unsigned>(r.deep));
      deep_at = r.ks[m], deep_overlap = r.overlap[m];
    }
    // Lane by lane in entry order, as the scalar loop adds them (book, apply_pair,
    // apply_dashpot, the couple).
    for (int m = 0; m < r.lanes; ++m) {
      if constexpr (Energy) elastic += r.ea[m];
      dissipated += r.slipped[m];  // +0 while sticking: the sum's bits are unchanged
      if constexpr (Energy) elastic += r.eb[m];
      if constexpr (M::couples) r.couple.template book<Energy>(m, elastic, dissipated, couples);
      if constexpr (kRecord)
        Mv::put(r.ent[m], r.out[m]);
      else if constexpr (kWidth<L> > 1)
        r.after.put(m, history_of(in.entries + r.ks[m]));
      double* si = sum + S::size * r.is[m];
      double* sj = sum + S::size * r.js[m];
      Mv::add(si, r.ai[m]);
      Mv::add(si + 4, r.bi[m]);
      Mv::add(si + 8, r.ci[m]);
      Mv::sub(sj, r.ai[m]);
      Mv::add(sj + 4, r.bj[m]);
      Mv::add(sj + 8, r.cj[m]);
      if constexpr (M::couples) r.couple.template scatter<S>(m, si, sj);
    }
  };
  Group a;
  for (std::size_t first = 0; first < n; first += W) {
    compute(first, a);
    scatter(a);
  }
  in.elastic = elastic, in.dissipated = dissipated, in.couples = couples;
  in.deep_at = deep_at, in.deep_overlap = deep_overlap;
}

// The 3-D screen on lanes (Screen3): the scalar screen's test, d^2 >= reach^2 for apart.
// Of the entries apart, those whose history is not all zero bits are listed for the
// caller, who releases the ones whose springs hold (the law's `holds`: a spring held has
// a nonzero field, so every such spring is listed). In a packing most entries apart have
// no history, and this test reads the entries' own cache lines without moving them into
// lanes: the paper's model's records of 4 doubles a group at once, a larger history
// entry by entry.
template <class Entry>
[[gnu::always_inline]] inline bool history_nonzero(const Entry& e) {
  constexpr std::size_t n = sizeof(e.history) / sizeof(std::uint64_t);
  std::uint64_t w[n];
  std::memcpy(w, &e.history, sizeof(w));
  std::uint64_t any = 0;
  for (std::size_t k = 0; k < n; ++k) any |= w[k];
  return any != 0;
}
template <class L, class M>
void screen_3d_on(Screen3<M>& in) {
  using Entry = typename ContactInputs<3, M>::Entry;
  using Mv = MoveOf<L>;
  constexpr int W = kWidth<L>;
  constexpr bool kRecord = sizeof(Entry) == 4 * sizeof(double);
  static_assert(offsetof(Entry, history) == 8 && sizeof(Entry) % sizeof(double) == 0,
                "an entry is i and j, then the history, in doubles");
  const double *x = in.x, *radius = in.radius;
  std::size_t k = in.from, n = in.count, held = in.held_count;
  for (; k + W <= in.to && n + W <= in.capacity && held + W <= in.capacity; k += W) {
    const Entry* e = in.entries + k;
    int is[W], js[W];
    for (int m = 0; m < W; ++m) is[m] = e[m].i, js[m] = e[m].j;
    const L reach = Mv::gather(radius, is) + Mv::gather(radius, js);
    const law::V<L, 3> dx = Mv::template row_differences<3>(x, is, js);
    const int apart = bits(law::dot(dx, dx) >= reach * reach);
    int with_history = 0;
    if constexpr (kRecord) {
      with_history = Mv::nonzero_tails(reinterpret_cast<const double*>(e));
    } else {
      for (int m = 0; m < W; ++m)
        if (apart >> m & 1) with_history |= history_nonzero(e[m]) << m;
    }
    n = Mv::append_lanes(in.touching, n, ~apart & ((1 << W) - 1), k);
    held = Mv::append_lanes(in.held, held, apart & with_history, k);
  }
  in.from = k, in.count = n, in.held_count = held;
}

// The 3-D loop for the run's flags, on lane type L (each unit's entry point calls it).
template <class L, class M>
void contacts_3d_on(ContactLoop3<M>& loop) {
  loop.energy ? contact_loop_3d<L, M, true>(loop) : contact_loop_3d<L, M, false>(loop);
}
// The 2-D loop for the run's flags.
template <class L, class M, bool SecondOrder>
void contacts_2d_in(std::size_t lo, std::size_t hi, ContactLoop<M>& loop) {
  loop.energy ? contact_loop_2d<L, M, true, SecondOrder>(lo, hi, loop)
              : contact_loop_2d<L, M, false, SecondOrder>(lo, hi, loop);
}
template <class L, class M>
void contacts_2d_on(std::size_t lo, std::size_t hi, ContactLoop<M>& loop) {
  loop.second_order ? contacts_2d_in<L, M, true>(lo, hi, loop)
                    : contacts_2d_in<L, M, false>(lo, hi, loop);
}

}  // namespace
}  // namespace edem::simd
