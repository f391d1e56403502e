#include "engine/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/simd/contact_loops.hpp"
#include "engine/simd/kernels.hpp"
#include "model/contact_table.hpp"
#include "model/planar_wall.hpp"

namespace edem {

template <int D, class M>
ContactsOf<D, M>::ContactsOf(const Scene<D>& scene, std::size_t elements) {
  ContactTable<M, D> table(scene);
  laws_ = std::move(table.pairs), wall_laws_ = std::move(table.walls);
  wall_history_.assign(scene.planar_walls.size(), std::vector<History>(elements, History::zero()));
  wall_near_.resize(scene.planar_walls.size());
}

template <int D, class M>
void ContactsOf<D, M>::rebuild(const PairContext<D>& c, double skin,
                               const std::vector<std::pair<int, int>>& exclude,
                               const std::vector<int>& mobile) {
  const auto& s = *c.state;
  neighbors_.build(s, skin, exclude);
  for (std::size_t w = 0; w < c.scene->planar_walls.size(); ++w) {
    const auto& wall = c.scene->planar_walls[w];
    auto& near = wall_near_[w];
    near.clear();
    for (int i : mobile) {
      const double reach = s.radius[i] + skin;
      const double d = wall_distance(wall, s.x[i]);
      if (d < reach) near.push_back(i);
    }
  }
}

// The vector contact loops' inputs (engine/simd/kernels.hpp), for the sums of `t`.
template <int D, class M>
void ContactsOf<D, M>::contact_inputs(simd::ContactInputs<D, M>& in, const Target<D>& t,
                                      bool energy, bool one_law, const PairContext<D>& c) {
  const auto& s = *c.state;
  in.x = s.x.data()->data(), in.v = s.v.data()->data();
  if constexpr (D == 3)
    in.omega = s.omega.data()->data();
  else
    in.omega = s.omega.data();
  in.radius = s.radius.data(), in.material = s.material.data();
  in.inv_mass = s.inv_mass.data(), in.inv_inertia = s.inv_inertia.data();
  in.n_materials = static_cast<int>(c.scene->materials.size());
  in.laws = laws_.data();
  in.entries = neighbors_.entries().data();
  in.sum = t.sum;
  in.dt = c.scene->dt, in.max_overlap = c.scene->max_overlap;
  in.one_law = one_law, in.energy = energy, in.dashpots = c.dashpots;
  in.elastic = in.dissipated = 0, in.couples = {};
  in.deep_overlap = 0;
}

// 3-D element-springs at contacts (the half-step scheme) for neighbour-list entries
// [lo, hi), a block at a time: first the screen, which lists the entries in contact and
// releases the tangential spring of a contact lost; then the law over the block's
// touching entries, one at a time or, with the vector loops, four at a time
// (engine/simd/contact_loops.hpp: the same operations and sums in the same order, so the same
// bits). Most entries of a packing are not in contact (in the settled simple cubic lattice of the
// benchmark, three in five): screened first, every lane of the law is a contact. The slip and the
// release dissipation are summed apart, added at the end.
template <int D, class M>
template <bool Energy>
void ContactsOf<D, M>::contacts_3d(std::size_t lo, std::size_t hi, const Target<D>& t,
                                   const PairContext<D>& c) {
  if constexpr (D == 3) {
    const auto& s = *c.state;
    const std::size_t nm = c.scene->materials.size();
    const int* material = s.material.data();
    const Coef* laws = laws_.data();
    const Coef law0 = laws_[0];
    const bool lanes = c.simd;
    auto* entries = neighbors_.entries().data();
    const Target<D> out = t;
    double elastic = 0, dissipated = 0, released = 0;
    CoupleLoss couples;
    std::size_t deep_at = hi;
    double deep_overlap = 0;
    // Entry indices fit 32 bits: 2^32 entries would be 128 GiB of list.
    constexpr std::size_t kBlock = 256;
    std::uint32_t touching[kBlock], held[kBlock];
    simd::ContactLoop3<M> loop{};
    simd::Screen3<M> screen{};
    const bool one = laws_.size() == 1;
    contact_inputs(loop, out, Energy, one, c);
    loop.touching = touching;
    loop.none = hi;
    screen.x = s.x.data()->data(), screen.radius = s.radius.data(), screen.entries = entries;
    screen.to = hi, screen.touching = touching, screen.held = held, screen.capacity = kBlock;
    // The springs of the entries the screen found apart that hold are released, in entry
    // order: their stored energy summed apart, added at the end.
    const auto release_held = [&] {
      for (std::size_t q = 0; q < screen.held_count; ++q) {
        auto& e = entries[held[q]];
        const Coef& law = one ? law0 : laws[material[e.i] * nm + material[e.j]];
        release_if_held<M, D>(law, e.history, released, couples);
      }
      screen.held_count = 0;
    };
    for (screen.from = lo; screen.from < hi;) {
      // A block: the screen on lanes as far as it goes, then on the lane of one to the
      // block's end (kBlock entries in contact, or the list's end).
      screen.count = 0, screen.held_count = 0;
      if (lanes) {
        c.lanes == 8 ? simd::screen_3d_avx512(screen) : simd::screen_3d_avx2(screen);
        release_held();
      }
      while (screen.count < kBlock && screen.from < hi) {
        simd::screen_3d_on<double>(screen);
        release_held();
      }
      const std::size_t n = screen.count;
      // The law over the block's touching entries: on lanes, or one at a time (the same
      // loop on the lane of one).
      loop.count = n;
      loop.elastic = elastic, loop.dissipated = dissipated, loop.couples = couples;
      loop.deep_at = deep_at, loop.deep_overlap = deep_overlap;
      if (!lanes)
        simd::contacts_3d_on<double>(loop);
      else
        c.lanes == 8 ? simd::contacts_3d_avx512(loop) : simd::contacts_3d_avx2(loop);
      elastic = loop.elastic, dissipated = loop.dissipated, couples = loop.couples;
      deep_at = loop.deep_at, deep_overlap = loop.deep_overlap;
    }
    if constexpr (Energy) t.tally->elastic_element += elastic;
    t.tally->dissipated += dissipated;
    t.tally->dissipated += released;
    if constexpr (M::couples) t.tally->couples.add(couples);
    if (deep_at != hi && !t.deep->hit)
      *t.deep = {true, entries[deep_at].i, entries[deep_at].j, deep_overlap};
  }
}

// Planar walls, for each wall's nearby elements among elements [e0, e1) (the near lists are
// in element order): only scenes that name walls pay for this.
template <int D, class M>
void ContactsOf<D, M>::with_walls(std::size_t e0, std::size_t e1, const Target<D>& t,
                                  const PairContext<D>& c) {
  const auto& s = *c.state;
  const double dt = c.scene->dt;
  const std::size_t nm = c.scene->materials.size();
  Vec<D> dashpot;
  Spin<D> couple = zero_spin<D>(), dash_couple = zero_spin<D>();
  for (std::size_t w = 0; w < c.scene->planar_walls.size(); ++w) {
    const auto& wall = c.scene->planar_walls[w];
    auto& hist = wall_history_[w];
    const auto& near = wall_near_[w];
    const auto first = [&near](std::size_t e) {
      return static_cast<std::size_t>(
          std::lower_bound(near.begin(), near.end(), static_cast<int>(e)) - near.begin());
    };
    const std::size_t lo = first(e0), hi = first(e1);
    for (std::size_t q = lo; q < hi; ++q) {
      const int i = near[q];
      const double gap = c.second_order ? c.gap_screen : 0.0;
      const auto hit = wall_frame<D>(wall, s.x[i], s.v[i], s.omega[i], s.radius[i], gap);
      const auto& law = wall_laws_[w * nm + s.material[i]];
      if (!hit || hit->second <= 0) {
        release_if_held<M, D>(law, hist[i], t.tally->dissipated, t.tally->couples);
        if (!hit) continue;
      }
      const auto& [f, overlap] = *hit;
      if (overlap > c.scene->max_overlap * s.radius[i] && !t.deep->hit)
        *t.deep = {true, i, -1, overlap};
      Vec<D> on_wall;
      // The wall is the law's body i: the element's couple is the opposite of i's.
      const auto inertia = [&](const Spin<D>& w) {
        auto p = wall_inertia<D>(w, s.radius[i], s.inv_mass[i], s.inv_inertia[i]);
        p.w_spring = -s.omega[i];  // the springs grow at the half-step spin
        return p;
      };
      if (c.second_order) {
        // The dashpots at the full-step velocity, the contact's onset and end within the
        // step; apart now but in contact for part of the cell: the dashpots only.
        const auto full =
            wall_frame<D>(wall, s.x[i], c.v_full[i], c.omega_full[i], s.radius[i], gap);
        const auto fr = contact_fractions(overlap, full->first.vn, f.vn, dt);
        if (overlap <= 0 && (fr.cell == 0 || !c.dashpots)) continue;
        auto none = History::zero();
        on_wall = element_spring_force<M, D>(law, overlap, f, full->first, fr, dt,
                                             overlap > 0 ? hist[i] : none, inertia(c.omega_full[i]),
                                             *t.tally, dashpot, couple, dash_couple);
      } else {
        on_wall = element_spring_force<M, D>(law, overlap, f, dt, hist[i], inertia(s.omega[i]),
                                             *t.tally, dashpot, couple, dash_couple);
      }
      t.sum[i].force -= on_wall;
      t.sum[i].moment += cross(Vec<D>(f.lj * f.n), on_wall);
      if (t.walls) {
        auto& load = t.walls[w];
        load.force += on_wall;
        if (c.dashpots) load.dashpot += dashpot;
        if (overlap > 0) load.stiffness += M::normal_stiffness(law, s.radius[i], overlap);
        load.contacts += overlap > 0;
      }
      if constexpr (M::couples) t.sum[i].moment -= couple;
      if (c.dashpots) {
        t.sum[i].dashpot_force -= dashpot;
        t.sum[i].dashpot_moment += cross(Vec<D>(f.lj * f.n), dashpot);
        if constexpr (M::couples) t.sum[i].dashpot_moment -= dash_couple;
      }
    }
  }
}

// 2-D element-springs at contacts (every pair in reach, bonded or not: both kinds of spring
// act on a pair at once, eq. 3), for neighbour-list entries [lo, hi), in the scene's
// dashpot scheme (engine/simd/contact_loops.hpp): four entries at a time with the vector
// loops, or one (the same loop on the lane of one), the same bits either way. (3-D:
// contacts_3d.)
template <int D, class M>
void ContactsOf<D, M>::contacts_2d(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy,
                                   bool one_law, const PairContext<D>& c) {
  if constexpr (D == 2) {
    if (lo == hi) return;
    simd::ContactLoop<M> loop;
    contact_inputs(loop, t, energy, one_law, c);
    // No pair can overlap by more than max_overlap x its smaller radius without exceeding
    // max_overlap x the smallest radius: one comparison screens almost every pair.
    loop.deep_screen = c.scene->max_overlap * c.r_min;
    loop.none = hi;
    loop.second_order = c.second_order;
    if (c.second_order) {
      loop.v_full = c.v_full->data(), loop.omega_full = c.omega_full;
      loop.gap_screen = c.gap_screen;
    }
    if (c.simd)
      simd::contacts_avx2(lo, hi, loop);
    else
      simd::contacts_2d_on<double>(lo, hi, loop);
    if (energy) t.tally->elastic_element += loop.elastic;
    t.tally->dissipated += loop.dissipated;
    if constexpr (M::couples) t.tally->couples.add(loop.couples);
    if (loop.deep_at != hi && !t.deep->hit) {
      const auto& e = neighbors_.entries()[loop.deep_at];
      *t.deep = {true, e.i, e.j, loop.deep_overlap};
    }
  }
}

// The loops' instances, chosen once per force evaluation.
template <int D, class M>
void ContactsOf<D, M>::between_elements(std::size_t lo, std::size_t hi, const Target<D>& t,
                                        bool energy, const PairContext<D>& c) {
  const bool one = laws_.size() == 1;
  if constexpr (D == 3) {
    // 3-D runs the half-step scheme only.
    energy ? contacts_3d<true>(lo, hi, t, c) : contacts_3d<false>(lo, hi, t, c);
  } else {
    contacts_2d(lo, hi, t, energy, one, c);
  }
}

template <int D, class M>
void ContactsOf<D, M>::pair_forces(const PairContext<D>& c, std::vector<PairForce<D>>& out) const {
  const auto& s = *c.state;
  const auto& scene = *c.scene;
  const std::size_t nm = scene.materials.size();
  SpringTally unbooked;  // the state is only read
  // The law at the current state with dt = 0: the force of the history as it stands.
  for (const auto& e : neighbors_.entries()) {
    const int i = e.i, j = e.j;
    const auto f = pair_frame<D>(s.x[i], s.x[j], s.v[i], s.v[j], s.omega[i], s.omega[j],
                                 s.radius[i], s.radius[j]);
    const double overlap = s.radius[i] + s.radius[j] - f.d;
    if (overlap <= 0) continue;
    auto h = e.history;
    Vec<D> dashpot;
    Spin<D> couple, dash_couple;
    const auto p = pair_inertia<D>(s.omega[i], s.omega[j], s.radius[i], s.radius[j], s.inv_mass[i],
                                   s.inv_mass[j], s.inv_inertia[i], s.inv_inertia[j]);
    const Vec<D> on_i =
        element_spring_force<M, D>(laws_[s.material[i] * nm + s.material[j]], overlap, f, 0.0, h, p,
                                   unbooked, dashpot, couple, dash_couple);
    out.push_back({PairForce<D>::Kind::ElementSpring, i, j, Vec<D>(s.x[i] + f.li * f.n),
                   -on_i.dot(f.n), (on_i - on_i.dot(f.n) * f.n).norm(), on_i});
  }
  for (std::size_t w = 0; w < scene.planar_walls.size(); ++w)
    for (int i : wall_near_[w]) {
      const auto hit =
          wall_frame<D>(scene.planar_walls[w], s.x[i], s.v[i], s.omega[i], s.radius[i]);
      if (!hit) continue;
      const auto& [f, overlap] = *hit;
      auto h = wall_history_[w][i];
      Vec<D> dashpot;
      Spin<D> couple, dash_couple;
      const auto p = wall_inertia<D>(s.omega[i], s.radius[i], s.inv_mass[i], s.inv_inertia[i]);
      const Vec<D> on_wall =
          element_spring_force<M, D>(wall_laws_[w * nm + s.material[i]], overlap, f, 0.0, h, p,
                                     unbooked, dashpot, couple, dash_couple);
      out.push_back({PairForce<D>::Kind::PlanarWall, i, static_cast<int>(w),
                     Vec<D>(s.x[i] - f.lj * f.n), -on_wall.dot(f.n),
                     (on_wall - on_wall.dot(f.n) * f.n).norm(), Vec<D>(-on_wall)});
    }
}

template <int D, class M>
std::pair<int, double> ContactsOf<D, M>::touching_stiffness(const std::vector<std::uint8_t>& member,
                                                            const PairContext<D>& c) const {
  const auto& s = *c.state;
  const std::size_t nm = c.scene->materials.size();
  int count = 0;
  double k = 0;
  for (const auto& e : neighbors_.entries()) {
    if (member[e.i] == member[e.j]) continue;
    const double overlap = s.radius[e.i] + s.radius[e.j] - (s.x[e.j] - s.x[e.i]).norm();
    if (overlap <= 0) continue;
    const double r_eff = reduced_radius(s.radius[e.i], s.radius[e.j]);
    k += M::normal_stiffness(laws_[s.material[e.i] * nm + s.material[e.j]], r_eff, overlap);
    ++count;
  }
  return {count, k};
}

template <int D, class M>
std::size_t ContactsOf<D, M>::memory_bytes() const {
  std::size_t b = bytes_held(neighbors_.entries()) + bytes_held(neighbors_.positions_at_build());
  for (const auto& h : wall_history_) b += bytes_held(h);
  return b;
}

template <int D, class M>
void ContactsOf<D, M>::save(CheckpointWriter& out) const {
  neighbors_.save(out);
  out.pod(static_cast<std::uint64_t>(wall_history_.size()));
  for (const auto& h : wall_history_) out.vec(h);
  for (const auto& near : wall_near_) out.vec(near);
}

template <int D, class M>
void ContactsOf<D, M>::restore(CheckpointReader& in, std::size_t n) {
  neighbors_.restore(in, n);
  if (in.pod<std::uint64_t>() != wall_history_.size())
    throw std::runtime_error("checkpoint does not match the scene");
  for (auto& h : wall_history_) {
    in.vec(h, n);
    if (h.size() != n) throw std::runtime_error("checkpoint does not match the scene");
  }
  for (auto& near : wall_near_) in.vec(near, n);
}

#define EDEM_CONTACTS(M)           \
  template class ContactsOf<2, M>; \
  template class ContactsOf<3, M>;
EDEM_FOR_EACH_CONTACT_MODEL(EDEM_CONTACTS)
#undef EDEM_CONTACTS

}  // namespace edem
