#include "engine/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "engine/simd/bond_loops.hpp"
#include "engine/simd/kernels.hpp"
#include "model/setup.hpp"

namespace edem {

template <int D>
Bonds<D>::Bonds(const Scene<D>& scene, const State<D>& state) {
  {
    const auto made = make_pore_springs(scene, state);
    springs_.assign(made.begin(), made.end());
  }
  // Where each block of kOpenBlock elements' springs start (the springs are sorted by i),
  // for the bond loop that makes the next step's first pass; left empty unless every
  // spring has i < j.
  if (!springs_.empty() &&
      std::all_of(springs_.begin(), springs_.end(), [](const auto& p) { return p.i < p.j; })) {
    for (std::size_t e = 0, k = 0;; e += kOpenBlock) {
      while (k < springs_.size() && static_cast<std::size_t>(springs_[k].i) < e) ++k;
      blocks_.push_back(k);
      if (e >= state.size()) break;
    }
  }
  for (const auto& p : springs_)
    without_contacts_ |= !scene.pore_spring_sets[p.set].element_springs;
  use_reference_law(false, scene);
}

template <int D>
void Bonds<D>::use_reference_law(bool on, const Scene<D>& scene) {
  // Sets whose springs the hot loop's short kernel evaluates, and the kernel's
  // coefficients per set.
  lean_sets_.clear();
  coefs_.clear();
  for (const auto& p : scene.pore_spring_sets) {
    lean_sets_.push_back(!on && !p.damped() && !p.beta_bending ? 1 : 0);
    coefs_.push_back(law::bond_coef(p));
  }
}

template <int D>
std::vector<std::pair<int, int>> Bonds<D>::bonded_only(const Scene<D>& scene) const {
  std::vector<std::pair<int, int>> out;
  if (!without_contacts_) return out;
  for (const auto& p : springs_)
    if (p.intact && !scene.pore_spring_sets[p.set].element_springs)
      out.emplace_back(std::min(p.i, p.j), std::max(p.i, p.j));
  std::sort(out.begin(), out.end());
  return out;
}

// A break as the run logs it, in both dimensions: the law's account of it, when, which
// spring, and where (the midpoint of the two centres).
template <int D>
BreakEvent break_event(const PairContext<D>& c, std::size_t k, const PoreSpring<D>& p,
                       const BreakLoad& load) {
  BreakEvent e;
  static_cast<BreakLoad&>(e) = load;
  e.time = c.time, e.step = c.steps, e.spring = k;
  e.i = p.i, e.j = p.j, e.set = p.set;
  for (int a = 0; a < D; ++a) e.at[a] = 0.5 * (c.state->x[p.i][a] + c.state->x[p.j][a]);
  return e;
}

// The reference law for spring k (2-D: whose line has turned by `turn`): a damped spring,
// one of a set with the bending criterion, or one near a break. Out of line, where the bond
// loop stops (Bonds::forces).
template <int D>
template <bool Energy>
[[gnu::noinline]] void Bonds<D>::reference(std::size_t k, double turn, const Target<D>& t,
                                           SpringTally& tally, const PairContext<D>& c) {
  if constexpr (D == 2) {
    const auto& s = *c.state;
    // Velocities enter only the dashpots (the springs are in total form): predicted at the
    // full step in the second-order scheme.
    const Vec<D>* v = c.second_order ? c.v_full : s.v.data();
    const Spin<D>* omega = c.second_order ? c.omega_full : s.omega.data();
    auto& p = springs_[k];
    const int i = p.i, j = p.j;
    const auto f =
        pair_frame<D>(s.x[i], s.x[j], v[i], v[j], omega[i], omega[j], s.radius[i], s.radius[j]);
    const PoreSpringSet& set = c.scene->pore_spring_sets[p.set];
    const double R = std::min(s.radius[i], s.radius[j]);
    auto load = pore_spring_evaluate<D, Energy>(set, p, f, turn, s.rotation[i], s.rotation[j],
                                                omega[i], omega[j], R, c.scene->dt, tally);
    if (load.broke) {
      t.breaks->push_back(break_event(c, k, p, *load.broke));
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
      if (c.dashpots) {
        apply_dashpot(t, i, j, f, load.dashpot_on_i);
        t.sum[i].dashpot_moment += load.dashpot_moment_i;
        t.sum[j].dashpot_moment -= load.dashpot_moment_i;
      }
    }
  } else {
    (void)turn;  // between spheres the springs keep no turn
    const auto& s = *c.state;
    auto& p = springs_[k];
    const int i = p.i, j = p.j;
    const PoreSpringSet& set = c.scene->pore_spring_sets[p.set];
    const auto l = sphere_bond_load(set, p, s.x[i], s.x[j], s.rotation[i], s.rotation[j], s.v[i],
                                    s.v[j], s.omega[i], s.omega[j]);
    if (const auto mode = sphere_bond_break(set, p, l)) {
      tally.dissipated +=
          sphere_bond_released(set, p, l, s.x[i], s.x[j], s.rotation[i], s.rotation[j], s.v[i],
                               s.v[j], s.omega[i], s.omega[j], c.scene->dt);
      p.intact = false;
      t.breaks->push_back(break_event(c, k, p, BreakLoad{*mode, l.d / p.d0, l.fn, l.fs()}));
      return;
    }
    if constexpr (Energy) tally.elastic_pore += l.elastic;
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
      if (c.dashpots) {
        si.dashpot_force += l.dashpot_on_i;
        sj.dashpot_force -= l.dashpot_on_i;
        si.dashpot_moment += mi;
        sj.dashpot_moment += mj;
      }
    }
  }
}

// Springs [lo, hi), with their fracture checks: the bond loop (engine/simd/bond_loops.hpp)
// on lanes, or on the lane of one, and where it stops the reference law or the lane of
// one, in spring order. The tallies are kept in a local copy (the same additions in the
// same order). `one`: every spring is of set 0, one the short law takes, whose
// coefficients stay in registers.
//
// Each spring's turn is found first (advance_turn, which moves its reference only when
// the line has left the series' range). An undamped spring of a set without the bending
// criterion, clear of both break criteria by a relative 1e-12, is then evaluated by the
// loop with the law's springs alone (pore_spring_2d.hpp: the reference law's operations,
// without the dashpots, which are zero, and the break event, which cannot happen), so its
// forces are the reference's to the bit. Every other spring goes through the reference law.
template <int D>
void Bonds<D>::forces(std::size_t lo, std::size_t hi, const Target<D>& t, bool energy,
                      const PairContext<D>& c) {
  if (lo == hi) return;
  SpringTally tally = *t.tally;
  simd::BondLoop<D> loop;
  loop.x = c.state->x.data()->data();
  if constexpr (D == 2)
    loop.rotation = c.state->rotation.data();
  else
    loop.rotation = c.state->rotation.data()->coeffs().data();
  loop.springs = springs_.data();
  if constexpr (D == 3) {
    using P = PoreSpring<3>;
    static_assert(offsetof(P, i) == offsetof(simd::SpringHead, i) &&
                  offsetof(P, j) == offsetof(simd::SpringHead, j) &&
                  offsetof(P, set) == offsetof(simd::SpringHead, set) &&
                  offsetof(P, intact) == offsetof(simd::SpringHead, intact));
    static_assert(offsetof(P, li0) == offsetof(P, d0) + 8 &&
                  offsetof(P, k_pb) == offsetof(P, d0) + 16 &&
                  offsetof(P, k_pt) == offsetof(P, d0) + 24 && sizeof(Eigen::Quaterniond) == 32);
    loop.layout = {sizeof(P), offsetof(P, d0), offsetof(P, frame_i), offsetof(P, frame_j)};
  }
  loop.sum = t.sum;
  loop.coefs = coefs_.data();
  loop.lean = lean_sets_.data();
  // One set whose springs the short law takes: no per-spring set lookup.
  loop.one_set = c.scene->pore_spring_sets.size() == 1 && lean_sets_[0] != 0;
  loop.energy = energy;
  loop.elastic_pore = &tally.elastic_pore;
  Target<D> target = t;  // with the loop's own tally
  target.tally = &tally;
  const auto reference_at = [&](const simd::BondStop& s) {
    energy ? reference<true>(s.at, s.turn, target, tally, c)
           : reference<false>(s.at, s.turn, target, tally, c);
  };
  // The loop on the lane of one over [from, to), the reference law where it stops.
  const auto one_lane = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to;) {
      const auto s = simd::pore_springs_on<double>(k, to, loop);
      if (s.kind == simd::BondStop::Done) break;
      reference_at(s);
      k = s.at + 1;
    }
  };
  if (!c.simd) {
    one_lane(lo, hi);
  } else {
    for (std::size_t k = lo; k < hi;) {
      simd::BondStop s;
      if constexpr (D == 2)
        s = simd::pore_springs_avx2(k, hi, loop);
      else
        s = c.lanes == 8 ? simd::pore_springs_3d_avx512(k, hi, loop)
                         : simd::pore_springs_3d_avx2(k, hi, loop);
      if (s.kind == simd::BondStop::Done) break;
      if (s.kind == simd::BondStop::Reference) {
        reference_at(s);
        k = s.at + 1;
      } else {
        one_lane(s.at, s.at + s.count);
        k = s.at + s.count;
      }
    }
  }
  *t.tally = tally;
}

template <int D>
std::vector<typename Bonds<D>::Output> Bonds<D>::outputs(const PairContext<D>& c) const {
  const auto& s = *c.state;
  const auto& sets = c.scene->pore_spring_sets;
  std::vector<Output> out(springs_.size());
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const auto& p = springs_[k];
    if (!p.intact) continue;
    auto& o = out[k];
    if constexpr (D == 2) {
      const auto f = pair_frame<2>(s.x[p.i], s.x[p.j], s.v[p.i], s.v[p.j], s.omega[p.i],
                                   s.omega[p.j], s.radius[p.i], s.radius[p.j]);
      const auto load = pore_spring_load<2>(sets[p.set], p, f, bond_turn(p, f.n), s.rotation[p.i],
                                            s.rotation[p.j], s.omega[p.i], s.omega[p.j]);
      o.fn = load.fn;
      o.fs = load.tangential.dot(load.t);
      o.fs_magnitude = load.tangential.norm();
      o.moment = load.moment;
      o.point = s.x[p.i] + f.li * f.n;
      o.on_i = -load.fn * f.n + load.tangential;
    } else {
      const auto load =
          sphere_bond_load(sets[p.set], p, s.x[p.i], s.x[p.j], s.rotation[p.i], s.rotation[p.j],
                           s.v[p.i], s.v[p.j], s.omega[p.i], s.omega[p.j]);
      o.fn = load.fn;
      o.fs = o.fs_magnitude = load.fs();
      o.moment = load.moment_i.norm();
      // At the common point, li0 d / d0 from i (where the dashpots act).
      o.point = s.x[p.i] + p.li0 * (load.d / p.d0) * load.n;
      o.on_i = load.force_on_i + load.dashpot_on_i;
    }
  }
  return out;
}

template <int D>
void Bonds<D>::pair_forces(const PairContext<D>& c, std::vector<PairForce<D>>& out) const {
  const auto loads = outputs(c);
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const auto& p = springs_[k];
    if (!p.intact) continue;
    out.push_back({PairForce<D>::Kind::PoreSpring, p.i, p.j, loads[k].point, loads[k].fn,
                   loads[k].fs_magnitude, loads[k].on_i});
  }
}

template <int D>
void Bonds<D>::restore(CheckpointReader& in) {
  // A staged run may change a set's coefficients: the springs' state (rest geometry,
  // turn, intact) comes from the checkpoint, their resolved stiffness from the scene.
  std::vector<double> a(springs_.size()), b(D == 3 ? springs_.size() : 0);
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    if constexpr (D == 2)
      a[k] = springs_[k].k_r;
    else
      a[k] = springs_[k].k_pb, b[k] = springs_[k].k_pt;
  }
  const std::size_t n = springs_.size();
  in.vec(springs_, n);
  if (springs_.size() != n) throw std::runtime_error("checkpoint does not match the scene");
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    if constexpr (D == 2)
      springs_[k].k_r = a[k];
    else
      springs_[k].k_pb = a[k], springs_[k].k_pt = b[k];
  }
}

template class Bonds<2>;
template class Bonds<3>;

}  // namespace edem
