// The pair loops of Fig. 6's force step (Simulation, simulation.hpp): element-springs at
// contacts between elements (2-D, and 3-D screened first) and with planar walls, and
// pore-springs, each loop in its scalar form and, where the processor has AVX2, four
// pairs at a time (simd_kernels.hpp, the same bits). The step, the element passes, the
// ledger and the stability checks are in simulation.cpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/simd/kernels.hpp"
#include "engine/simulation.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/planar_wall.hpp"

namespace edem {

namespace {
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
}  // namespace

template <int D>
inline void Simulation<D>::apply_pair(const Target& t, int i, int j, const PairFrame<D>& f,
                                      const Vec<D>& on_i) {
  auto &si = t.sum[i], &sj = t.sum[j];
  add_at_common_point<D>(si.force, sj.force, si.moment, sj.moment, f, on_i);
}

template <int D>
inline void Simulation<D>::apply_dashpot(const Target& t, int i, int j, const PairFrame<D>& f,
                                         const Vec<D>& on_i) {
  auto &si = t.sum[i], &sj = t.sum[j];
  add_at_common_point<D>(si.dashpot_force, sj.dashpot_force, si.dashpot_moment, sj.dashpot_moment,
                         f, on_i);
}

// The vector contact loops' inputs (engine/simd/kernels.hpp), for the sums of `t`.
template <int D>
void Simulation<D>::contact_inputs(simd::ContactInputs<D>& in, const Target& t, bool energy,
                                   bool one_law) {
  const auto& s = state_;
  in.x = s.x.data()->data(), in.v = s.v.data()->data();
  if constexpr (D == 3)
    in.omega = s.omega.data()->data();
  else
    in.omega = s.omega.data();
  in.radius = s.radius.data(), in.material = s.material.data();
  in.n_materials = static_cast<int>(scene_.materials.size());
  in.laws = laws_.data();
  in.entries = neighbors_.entries().data();
  in.sum = t.sum;
  in.dt = scene_.dt, in.max_overlap = scene_.max_overlap;
  in.one_law = one_law, in.energy = energy, in.dashpots = dashpots_;
}

// A contact's ledger terms, in the order every loop books them: stored (normal), slipped,
// stored (tangential). Without `Energy` the stored energy is left out (the compiler drops
// its sum); slip dissipation is always booked.
template <bool Energy, int D>
[[gnu::always_inline]] inline void book(const law::ContactForce<double, D>& f, double& elastic,
                                        double& dissipated) {
  if constexpr (Energy) elastic += f.stored_normal;
  if (f.slip) dissipated += f.slipped;
  if constexpr (Energy) elastic += f.stored_tangential;
}

// 2-D element-springs at contacts (every pair in reach, bonded or not: both kinds of spring
// act on a pair at once, eq. 3), for neighbour-list entries [lo, hi). The hot loop: the
// inputs are read through local pointers and the sums kept in locals, so that the
// compiler need not reload them after every force write.
template <int D>
template <bool Energy, bool OneLaw, bool SecondOrder>
void Simulation<D>::contacts(std::size_t lo, std::size_t hi, const Target& t) {
  const auto& s = state_;
  const double dt = scene_.dt, max_overlap = scene_.max_overlap;
  // No pair can overlap by more than max_overlap x its smaller radius without exceeding
  // max_overlap x the smallest radius: one comparison screens almost every pair.
  const double deep_screen = max_overlap * r_min_;
  const std::size_t nm = scene_.materials.size();
  const Vec<D>* x = s.x.data();
  const Vec<D>* v = s.v.data();
  const Spin<D>* omega = s.omega.data();
  // The dashpots' velocities: predicted at the full step in the second-order scheme.
  const Vec<D>* v_dash = SecondOrder ? v_full_.data() : v;
  const Spin<D>* omega_dash = SecondOrder ? omega_full_.data() : omega;
  // Pairs apart by less than this may come into contact within the step's time cell.
  const double reach_screen = SecondOrder ? gap_screen_ : 0.0;
  const double* radius = s.radius.data();
  const int* material = s.material.data();
  const ContactCoef* laws = laws_.data();
  // One parameter set (the common case, `OneLaw`): its law in a local, which no force
  // write can alias, so it stays in registers.
  const ContactCoef law0 = laws_[0];
  const bool dashpots = dashpots_;
  auto* entries = neighbors_.entries().data();
  const Target out = t;  // a local copy: its pointers stay in registers
  double elastic = 0, dissipated = 0;
  // A 2-D pair's force -fn n + ft t on i at the common point, and its dashpot share (when
  // `dash`), onto both elements: i turns by l_i ft and j by l_j ft (n x t = 1).
  // (Generic, so that a 3-D instance never compiles its body.)
  auto add_2d = [&out](int i, int j, const auto& g, const auto& f, bool dash) {
    const Vec<D> on_i = force_on_i<double, D>(f, g.n);
    auto& si = out.sum[i];
    auto& sj = out.sum[j];
    si.force += on_i;
    sj.force -= on_i;
    si.moment += g.li * f.ft;
    sj.moment += g.lj * f.ft;
    if (dash) {
      const Vec<D> d = dashpot_on_i<double, D>(f, g.n);
      const double dash_t = f.slip ? 0.0 : f.dash_t;
      si.dashpot_force += d;
      sj.dashpot_force -= d;
      si.dashpot_moment += g.li * dash_t;
      sj.dashpot_moment += g.lj * dash_t;
    }
  };
  // The first pair too deep (hi: none), named after the loop: keeping the entry index
  // rather than the pair keeps i and j in plain integer registers.
  std::size_t deep_at = hi;
  double deep_overlap = 0;
  for (std::size_t k = lo; k < hi; ++k) {
    auto& e = entries[k];
    const int i = e.i, j = e.j;
    const double reach = radius[i] + radius[j];
    const Vec<D> dx = x[j] - x[i];
    const double d2 = dx.squaredNorm();
    const ContactCoef& law = OneLaw ? law0 : laws[material[i] * nm + material[j]];
    if (d2 >= reach * reach) {
      if (ElementSpring::holds(e.history)) {
        // Contact lost: the springs' stored energy is released.
        dissipated += ElementSpring::released(law, e.history);
        e.history = ContactHistory<D>::zero();
      }
      if constexpr (SecondOrder && D == 2) {
        // Apart now, but in contact for part of the time cell (just before the contact
        // begins, just after it ends): the dashpots' share of that part.
        const double outer = reach + reach_screen;
        if (!dashpots || d2 >= outer * outer) continue;
        auto g = law::frame_geometry<double, D>(dx, d2, radius[i], radius[j]);
        const Vec<D> dvf = v_dash[j] - v_dash[i];
        const double vnf = dvf.dot(g.n);
        const double cell = contact_fractions(reach - g.d, vnf, 0.0, dt).cell;
        if (cell == 0) continue;
        law::relative_velocity(g, dvf, omega_dash[i], omega_dash[j]);
        auto none = ContactHistory<D>::zero();
        const law::ContactMotion<double, D> m{0.0, g.vn, g.vt, 0.0, g.n};
        const auto f = ElementSpring::evaluate(law, m, dt, law::Fractions<double>{cell, 0.0}, none);
        book<true>(f, elastic, dissipated);
        add_2d(i, j, g, f, true);
      }
      continue;
    }
    {
      // The pair frame: t = perp(n); the relative velocity at the common point is
      // (v_j - v_i) - (w_j l_j + w_i l_i) t (law::relative_velocity).
      const auto g = law::frame_of<double, D>(dx, d2, Vec<D>(v[j] - v[i]), omega[i], omega[j],
                                              radius[i], radius[j]);
      const double overlap = reach - g.d;
      if (overlap > deep_screen && overlap > max_overlap * std::min(radius[i], radius[j]) &&
          deep_at == hi)
        deep_at = k, deep_overlap = overlap;
      law::ContactForce<double, D> f;
      if constexpr (SecondOrder) {
        auto full = g;
        law::relative_velocity(full, Vec<D>(v_dash[j] - v_dash[i]), omega_dash[i], omega_dash[j]);
        // The onset within the step from the full-step normal velocity too: its O(dt^2)
        // difference from the half-step one moves only a first increment, by O(dt^3).
        const auto c = contact_fractions(overlap, full.vn, full.vn, dt);
        const law::ContactMotion<double, D> m{overlap, full.vn, full.vt, g.vt, g.n};
        f = ElementSpring::evaluate(law, m, dt, law::Fractions<double>{c.cell, c.step}, e.history);
      } else {
        const law::ContactMotion<double, D> m{overlap, g.vn, g.vt, g.vt, g.n};
        f = ElementSpring::evaluate(law, m, dt, law::Whole{}, e.history);
      }
      book<true>(f, elastic, dissipated);
      add_2d(i, j, g, f, dashpots);
    }
  }
  if constexpr (Energy) t.tally->elastic_element += elastic;
  t.tally->dissipated += dissipated;
  if (deep_at != hi && !t.deep->hit)
    *t.deep = {true, entries[deep_at].i, entries[deep_at].j, deep_overlap};
}

// 3-D element-springs at contacts (the half-step scheme) for neighbour-list entries
// [lo, hi), a block at a time: first the screen, which lists the entries in contact and
// releases the tangential spring of a contact lost; then the law over the block's
// touching entries, one at a time or, with the vector loops, four at a time
// (simd_kernels.hpp: the same operations and sums in the same order, so the same bits).
// Most entries of a packing are not in contact (in the settled simple cubic lattice of
// the benchmark, three in five): screened first, every lane of the law is a contact.
// The slip and the release dissipation are summed apart, added at the end.
template <int D>
template <bool Energy, bool OneLaw>
void Simulation<D>::contacts_3d(std::size_t lo, std::size_t hi, const Target& t) {
  if constexpr (D == 3) {
    const auto& s = state_;
    const double dt = scene_.dt, max_overlap = scene_.max_overlap;
    const std::size_t nm = scene_.materials.size();
    const Vec<D>* x = s.x.data();
    const Vec<D>* v = s.v.data();
    const Spin<D>* omega = s.omega.data();
    const double* radius = s.radius.data();
    const int* material = s.material.data();
    const ContactCoef* laws = laws_.data();
    const ContactCoef law0 = laws_[0];
    const bool dashpots = dashpots_;
    auto* entries = neighbors_.entries().data();
    const Target out = t;
    double elastic = 0, dissipated = 0, released = 0;
    std::size_t deep_at = hi;
    double deep_overlap = 0;
    // Entry indices fit 32 bits: 2^32 entries would be 128 GiB of list.
    constexpr std::size_t kBlock = 256;
    std::uint32_t touching[kBlock];
    simd::ContactLoop3 loop{};
    if (simd_) {
      contact_inputs(loop, out, Energy, OneLaw);
      loop.touching = touching;
      loop.none = hi;
    }
    for (std::size_t k = lo; k < hi;) {
      std::size_t n = 0;
      for (; k < hi && n < kBlock; ++k) {
        auto& e = entries[k];
        const double reach = radius[e.i] + radius[e.j];
        // In contact unless d^2 >= reach^2 (a NaN distance counts as in contact).
        const bool apart = (x[e.j] - x[e.i]).squaredNorm() >= reach * reach;
        touching[n] = static_cast<std::uint32_t>(k);
        n += apart ? 0 : 1;
        if (apart && ElementSpring::holds(e.history)) {
          // Contact lost: the springs' stored energy is released.
          const ContactCoef& law = OneLaw ? law0 : laws[material[e.i] * nm + material[e.j]];
          released += ElementSpring::released(law, e.history);
          e.history = ContactHistory<D>::zero();
        }
      }
      if (simd_) {
        loop.count = n;
        loop.elastic = elastic, loop.dissipated = dissipated;
        loop.deep_at = deep_at, loop.deep_overlap = deep_overlap;
        simd::contacts_3d_avx2(loop);
        elastic = loop.elastic, dissipated = loop.dissipated;
        deep_at = loop.deep_at, deep_overlap = loop.deep_overlap;
        continue;
      }
      for (std::size_t m = 0; m < n; ++m) {
        auto& e = entries[touching[m]];
        const int i = e.i, j = e.j;
        const ContactCoef& law = OneLaw ? law0 : laws[material[i] * nm + material[j]];
        const Vec<D> dx = x[j] - x[i];
        const auto g = law::frame_of<double, D>(dx, dx.squaredNorm(), Vec<D>(v[j] - v[i]), omega[i],
                                                omega[j], radius[i], radius[j]);
        const double overlap = radius[i] + radius[j] - g.d;
        if (overlap > max_overlap * std::min(radius[i], radius[j]) && deep_at == hi)
          deep_at = touching[m], deep_overlap = overlap;
        const law::ContactMotion<double, D> motion{overlap, g.vn, g.vt, g.vt, g.n};
        const auto f = ElementSpring::evaluate(law, motion, dt, law::Whole{}, e.history);
        book<true>(f, elastic, dissipated);
        const PairFrame<D> frame{g.n, g.d, g.li, g.lj, g.vn, g.vt};
        apply_pair(out, i, j, frame, force_on_i<double, D>(f, g.n));
        if (dashpots) apply_dashpot(out, i, j, frame, dashpot_on_i<double, D>(f, g.n));
      }
    }
    if constexpr (Energy) t.tally->elastic_element += elastic;
    t.tally->dissipated += dissipated;
    t.tally->dissipated += released;
    if (deep_at != hi && !t.deep->hit)
      *t.deep = {true, entries[deep_at].i, entries[deep_at].j, deep_overlap};
  }
}

// Planar walls, for each wall's nearby elements among elements [e0, e1) (the near lists are
// in element order): only scenes that name walls pay for this.
template <int D>
void Simulation<D>::wall_contacts(std::size_t e0, std::size_t e1, const Target& t) {
  auto& s = state_;
  const double dt = scene_.dt;
  const std::size_t nm = scene_.materials.size();
  Vec<D> dashpot;
  for (std::size_t w = 0; w < scene_.planar_walls.size(); ++w) {
    const auto& wall = scene_.planar_walls[w];
    auto& hist = wall_history_[w];
    const auto& near = wall_near_[w];
    const auto first = [&near](std::size_t e) {
      return static_cast<std::size_t>(
          std::lower_bound(near.begin(), near.end(), static_cast<int>(e)) - near.begin());
    };
    const std::size_t lo = first(e0), hi = first(e1);
    for (std::size_t q = lo; q < hi; ++q) {
      const int i = near[q];
      const double gap = second_order_ ? gap_screen_ : 0.0;
      const auto hit = wall_frame<D>(wall, s.x[i], s.v[i], s.omega[i], s.radius[i], gap);
      const auto& law = wall_laws_[w * nm + s.material[i]];
      if (!hit || hit->second <= 0) {
        if (ElementSpring::holds(hist[i])) {
          t.tally->dissipated += ElementSpring::released(law, hist[i]);
          hist[i] = ContactHistory<D>::zero();
        }
        if (!hit) continue;
      }
      const auto& [f, overlap] = *hit;
      if (overlap > scene_.max_overlap * s.radius[i] && !t.deep->hit)
        *t.deep = {true, i, -1, overlap};
      Vec<D> on_wall;
      if (second_order_) {
        // The dashpots at the full-step velocity, the contact's onset and end within the
        // step; apart now but in contact for part of the cell: the dashpots only.
        const auto full = wall_frame<D>(wall, s.x[i], v_full_[i], omega_full_[i], s.radius[i], gap);
        const auto c = contact_fractions(overlap, full->first.vn, f.vn, dt);
        if (overlap <= 0 && (c.cell == 0 || !dashpots_)) continue;
        auto none = ContactHistory<D>::zero();
        on_wall = element_spring_force<D>(law, overlap, f, full->first, c, dt,
                                          overlap > 0 ? hist[i] : none, t.tally->elastic_element,
                                          t.tally->dissipated, dashpot);
      } else {
        on_wall = element_spring_force<D>(law, overlap, f, dt, hist[i], t.tally->elastic_element,
                                          t.tally->dissipated, dashpot);
      }
      t.sum[i].force -= on_wall;
      t.sum[i].moment += cross(Vec<D>(f.lj * f.n), on_wall);
      if (dashpots_) {
        t.sum[i].dashpot_force -= dashpot;
        t.sum[i].dashpot_moment += cross(Vec<D>(f.lj * f.n), dashpot);
      }
    }
  }
}

template <int D>
void Simulation<D>::use_simd_kernels(bool on) {
  simd_ = on && simd::avx2_available();
}

template <int D>
void Simulation<D>::use_reference_bond_law(bool on) {
  // Sets whose springs the hot loop's short kernel evaluates (pore_springs()), and the
  // kernel's coefficients per set.
  lean_sets_.clear();
  bond_coefs_.clear();
  for (const auto& p : scene_.pore_spring_sets) {
    lean_sets_.push_back(!on && !p.damped() && !p.beta_bending ? 1 : 0);
    bond_coefs_.push_back(law::bond_coef(p));
  }
}

// The reference law for spring k, whose line has turned by `turn` (pore_springs()): a
// damped spring, one of a set with the bending criterion, or one near a break. Out of
// line, so that the short kernel's loop keeps its values in registers.
template <int D>
template <bool Energy>
[[gnu::noinline]] void Simulation<D>::pore_spring_reference(std::size_t k, double turn,
                                                            const Target& t, SpringTally& tally) {
  const auto& s = state_;
  // Velocities enter only the dashpots (the springs are in total form): predicted at the
  // full step in the second-order scheme.
  const auto& v = second_order_ ? v_full_ : s.v;
  const auto& omega = second_order_ ? omega_full_ : s.omega;
  auto& p = springs_[k];
  const int i = p.i, j = p.j;
  const auto f =
      pair_frame<D>(s.x[i], s.x[j], v[i], v[j], omega[i], omega[j], s.radius[i], s.radius[j]);
  const PoreSpringSet& set = scene_.pore_spring_sets[p.set];
  const double R = std::min(s.radius[i], s.radius[j]);
  auto load = pore_spring_evaluate<D, Energy>(set, p, f, turn, s.rotation[i], s.rotation[j],
                                              omega[i], omega[j], R, scene_.dt, tally);
  if (load.broke) {
    load.broke->time = time_;
    load.broke->step = steps_;
    load.broke->spring = k;
    t.breaks->push_back(*load.broke);
    return;
  }
  t.sum[i].force += load.force_on_i;
  t.sum[j].force -= load.force_on_i;
  t.sum[i].moment += load.moment_i;
  t.sum[j].moment += load.moment_j;
  if (set.damped()) {
    apply_pair(t, i, j, f, load.dashpot_on_i);
    t.sum[i].moment += load.dashpot_moment_i;
    t.sum[j].moment -= load.dashpot_moment_i;
    if (dashpots_) {
      apply_dashpot(t, i, j, f, load.dashpot_on_i);
      t.sum[i].dashpot_moment += load.dashpot_moment_i;
      t.sum[j].dashpot_moment -= load.dashpot_moment_i;
    }
  }
}

// Pore-springs [lo, hi), with their fracture checks. The state is read through local
// pointers and the tallies kept in a local copy (the same additions in the same order),
// so that nothing is reloaded after each force write. Without `Energy` the stored energy
// is left out, as in contacts(). `OneSet`: every spring is of set 0, one the short
// kernel takes, whose coefficients stay in registers.
//
// Each spring's turn is found first (advance_turn, which moves its reference only when
// the line has left the series' range). An undamped spring of a set without the bending
// criterion, clear of both break criteria by a relative 1e-12, is then evaluated here:
// the reference law's operations in its order (pore_spring_evaluate), without the
// velocities (its dashpots are zero) and the break event (it does not break), so its
// forces are the reference's to the bit. Every other spring (damped, bending criterion,
// or near a break) goes through the reference law, which alone decides a break.
template <int D>
template <bool Energy, bool OneSet>
void Simulation<D>::pore_springs(std::size_t lo, std::size_t hi, const Target& t) {
  if constexpr (D == 2) {
    const auto& s = state_;
    const Vec<D>* x = s.x.data();
    const Rotation<D>* rotation = s.rotation.data();
    const std::uint8_t* lean = lean_sets_.data();
    const law::BondCoef<double>* coefs = bond_coefs_.data();
    const law::BondCoef<double> coef0 = bond_coefs_[0];
    PoreSpring<D>* springs = springs_.data();
    ElementSum<D>* sum = t.sum;
    SpringTally tally = *t.tally;
    for (std::size_t k = lo; k < hi; ++k) {
      // The springs are read in order: ask for them well ahead (the hardware
      // prefetcher alone leaves the loop waiting on them from 1e5 elements).
      __builtin_prefetch(springs + k + 16, 0);
      auto& p = springs[k];
      if (!p.intact) continue;
      const int i = p.i, j = p.j;
      const Vec<D> dx = x[j] - x[i];
      const auto line = law::line_of<double, D>(dx, dx.squaredNorm());
      const double turn = advance_turn(p, line.n);
      if (OneSet || lean[p.set] != 0) {
        const law::BondCoef<double>& c = OneSet ? coef0 : coefs[p.set];
        const law::BondRest<double> rest = law::bond_rest(p);
        const auto f =
            law::bond_springs<double>(c, rest, line.d, line.n, turn, rotation[i], rotation[j]);
        if (law::clear_of_breaks<double>(c, rest, f, line.d)) {
          if constexpr (Energy) tally.elastic_pore += f.elastic;
          sum[i].force += f.on_i;
          sum[j].force -= f.on_i;
          sum[i].moment += f.moment_i;
          sum[j].moment += f.moment_j;
          continue;
        }
      }
      pore_spring_reference<Energy>(k, turn, t, tally);
    }
    *t.tally = tally;
  }
}

// The scalar bond loop's instances.
template <int D>
void Simulation<D>::pore_springs_scalar(std::size_t lo, std::size_t hi, const Target& t,
                                        bool energy, bool one_set) {
  // The 2-D kernels (between spheres, pore_springs calls sphere_bond_load).
  if constexpr (D == 2) {
    if (energy)
      one_set ? pore_springs<true, true>(lo, hi, t) : pore_springs<true, false>(lo, hi, t);
    else
      one_set ? pore_springs<false, true>(lo, hi, t) : pore_springs<false, false>(lo, hi, t);
  }
}

// The bond loop four springs at a time (simd_kernels.hpp): the same operations in the same
// order as the scalar kernel above, so the same bits. Groups it does not take (a broken
// spring, a reference direction to move) go to the scalar kernel, and springs not lean
// or near a break to the reference law, in spring order.
template <int D>
void Simulation<D>::pore_springs_avx2(std::size_t lo, std::size_t hi, const Target& t, bool energy,
                                      bool one_set) {
  // 2-D (the 3-D bond loop is the reference law, pore_springs).
  if constexpr (D == 2) {
    struct Context {
      Simulation* sim;
      Target target;  // with the loop's own tally
      bool energy, one_set;
    };
    SpringTally tally = *t.tally;
    Context c{this, t, energy, one_set};
    c.target.tally = &tally;
    simd::BondLoop loop;
    loop.x = state_.x.data()->data();
    loop.rotation = state_.rotation.data();
    loop.springs = springs_.data();
    loop.sum = t.sum;
    loop.coefs = bond_coefs_.data();
    loop.lean = lean_sets_.data();
    loop.one_set = one_set, loop.energy = energy;
    loop.elastic_pore = &tally.elastic_pore;
    loop.context = &c;
    loop.scalar = [](void* p, std::size_t a, std::size_t b) {
      auto& c = *static_cast<Context*>(p);
      c.sim->pore_springs_scalar(a, b, c.target, c.energy, c.one_set);
    };
    loop.reference = [](void* p, std::size_t k, double turn) {
      auto& c = *static_cast<Context*>(p);
      c.energy ? c.sim->template pore_spring_reference<true>(k, turn, c.target, *c.target.tally)
               : c.sim->template pore_spring_reference<false>(k, turn, c.target, *c.target.tally);
    };
    simd::pore_springs_avx2(lo, hi, loop);
    *t.tally = tally;
  }
}

// The 2-D contact loop four entries at a time (simd_kernels.hpp; the half-step scheme):
// the scalar loop's operations and sums in its order, so the same bits. (3-D: contacts_3d.)
template <int D>
void Simulation<D>::contacts_avx2(std::size_t lo, std::size_t hi, const Target& t, bool energy,
                                  bool one_law) {
  if constexpr (D == 2) {
    if (lo == hi) return;
    simd::ContactLoop loop;
    contact_inputs(loop, t, energy, one_law);
    loop.deep_screen = scene_.max_overlap * r_min_;
    simd::contacts_avx2(lo, hi, loop);
    if (energy) t.tally->elastic_element += loop.elastic;
    t.tally->dissipated += loop.dissipated;
    if (loop.deep_at != hi && !t.deep->hit) {
      const auto& e = neighbors_.entries()[loop.deep_at];
      *t.deep = {true, e.i, e.j, loop.deep_overlap};
    }
  }
}

// The pair loops' instances, chosen once per force evaluation.
template <int D>
void Simulation<D>::contacts(std::size_t lo, std::size_t hi, const Target& t, bool energy) {
  const bool one = laws_.size() == 1;
  if constexpr (D == 3) {
    // 3-D runs the half-step scheme only.
    if (energy)
      one ? contacts_3d<true, true>(lo, hi, t) : contacts_3d<true, false>(lo, hi, t);
    else
      one ? contacts_3d<false, true>(lo, hi, t) : contacts_3d<false, false>(lo, hi, t);
  } else if (simd_ && !second_order_) {
    contacts_avx2(lo, hi, t, energy, one);
  } else if (second_order_) {
    if (energy)
      one ? contacts<true, true, true>(lo, hi, t) : contacts<true, false, true>(lo, hi, t);
    else
      one ? contacts<false, true, true>(lo, hi, t) : contacts<false, false, true>(lo, hi, t);
  } else if (energy) {
    one ? contacts<true, true, false>(lo, hi, t) : contacts<true, false, false>(lo, hi, t);
  } else {
    one ? contacts<false, true, false>(lo, hi, t) : contacts<false, false, false>(lo, hi, t);
  }
}

template <int D>
void Simulation<D>::pore_springs(std::size_t lo, std::size_t hi, const Target& t, bool energy) {
  if constexpr (D == 3) {
    // Between spheres: the reference law (sphere_bond.hpp), a spring at a time.
    const auto& s = state_;
    SpringTally tally = *t.tally;
    for (std::size_t k = lo; k < hi; ++k) {
      auto& p = springs_[k];
      if (!p.intact) continue;
      const int i = p.i, j = p.j;
      const PoreSpringSet& set = scene_.pore_spring_sets[p.set];
      const auto l = sphere_bond_load(set, p, s.x[i], s.x[j], s.rotation[i], s.rotation[j], s.v[i],
                                      s.v[j], s.omega[i], s.omega[j]);
      if (const auto mode = sphere_bond_break(set, p, l)) {
        tally.dissipated +=
            sphere_bond_released(set, p, l, s.x[i], s.x[j], s.rotation[i], s.rotation[j], s.v[i],
                                 s.v[j], s.omega[i], s.omega[j], scene_.dt);
        p.intact = false;
        BreakEvent e;
        e.time = time_, e.step = steps_, e.spring = k;
        e.i = i, e.j = j, e.set = p.set, e.mode = *mode;
        e.ratio = l.d / p.d0, e.fn = l.fn, e.fs = l.fs();
        t.breaks->push_back(e);
        continue;
      }
      if (energy) tally.elastic_pore += l.elastic;
      auto& si = t.sum[i];
      auto& sj = t.sum[j];
      si.force += l.force_on_i;
      sj.force -= l.force_on_i;
      si.moment += l.moment_i;
      sj.moment += l.moment_j;
      if (set.damped()) {
        const auto [mi, mj] = sphere_bond_dashpot_moments(l);
        si.force += l.dashpot_on_i;
        sj.force -= l.dashpot_on_i;
        si.moment += mi;
        sj.moment += mj;
        if (dashpots_) {
          si.dashpot_force += l.dashpot_on_i;
          sj.dashpot_force -= l.dashpot_on_i;
          si.dashpot_moment += mi;
          sj.dashpot_moment += mj;
        }
      }
    }
    *t.tally = tally;
  } else {
    if (lo == hi) return;
    // One set whose springs the short kernel takes: no per-spring set lookup.
    const bool one = scene_.pore_spring_sets.size() == 1 && lean_sets_[0] != 0;
    if (simd_) {
      pore_springs_avx2(lo, hi, t, energy, one);
      return;
    }
    pore_springs_scalar(lo, hi, t, energy, one);
  }
}

// The members simulation.cpp calls, for both dimensions (the loops' instances follow).
#define EDEM_PAIR_LOOPS(D)                                                                  \
  template void Simulation<D>::contacts(std::size_t, std::size_t, const Target&, bool);     \
  template void Simulation<D>::pore_springs(std::size_t, std::size_t, const Target&, bool); \
  template void Simulation<D>::wall_contacts(std::size_t, std::size_t, const Target&);      \
  template void Simulation<D>::use_simd_kernels(bool);                                      \
  template void Simulation<D>::use_reference_bond_law(bool);
EDEM_PAIR_LOOPS(2)
EDEM_PAIR_LOOPS(3)
#undef EDEM_PAIR_LOOPS

}  // namespace edem
