#include "engine/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

#include "core/environment.hpp"
#include "core/errors.hpp"
#include "engine/element_step.hpp"
#include "engine/simd/kernels.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/planar_wall.hpp"
#include "model/setup.hpp"

namespace edem {

template <int D>
Simulation<D>::Simulation(Scene<D> scene) : scene_(std::move(scene)) {
  // Renumbering at set-up, before anything indexes the elements: everything below is
  // built from the scene in cell order (the perturbations follow the elements' ids).
  auto& elements = scene_.elements;
  if (!elements.empty() &&
      elements.size() >= environment_count("EDEM_RENUMBER_FROM", scene_.renumber_from)) {
    const std::vector<int> order = cell_order<D>(elements);
    bool moved = false;
    for (std::size_t k = 0; k < order.size(); ++k) moved |= order[k] != static_cast<int>(k);
    if (moved) {
      std::vector<ElementSpec<D>> sorted;
      sorted.reserve(elements.size());
      input_order_.resize(elements.size());
      for (std::size_t k = 0; k < order.size(); ++k) {
        sorted.push_back(std::move(elements[order[k]]));
        input_order_[order[k]] = static_cast<int>(k);
      }
      elements = std::move(sorted);
    }
  }
  state_ = make_state<D>(scene_);
  contacts_.emplace(scene_, state_.size());
  for (const auto& load : scene_.loads) {
    std::vector<int> members;
    for (std::size_t i = 0; i < state_.size(); ++i)
      if (state_.group[i] == load.group && !state_.wall[i]) members.push_back(static_cast<int>(i));
    load_members_.push_back(std::move(members));
  }
  for (std::size_t i = 0; i < state_.size(); ++i)
    if (!state_.wall[i]) mobile_.push_back(static_cast<int>(i));
  all_mobile_ = mobile_.size() == state_.size();

  if constexpr (D == 3) {
    // What the 3-D bond law (sphere_bond.hpp) and the 3-D contact law do not model yet.
    for (const auto& p : scene_.pore_spring_sets)
      if (p.beta_bending && !scene_.pore_spring_rules.empty())
        throw std::invalid_argument("beta_bending between spheres (3-D) is not built yet");
    if (scene_.dashpots == Scene<D>::DashpotScheme::SecondOrder)
      throw std::invalid_argument("the second-order dashpot scheme in 3-D is not built yet");
  }
  walls_ = Walls<D>(scene_, state_);
  wall_loads_.resize(scene_.planar_walls.size());
  bonds_.emplace(scene_, state_);
  for (const auto& m : scene_.materials) dashpots_ |= scene_.contact_law.damped(m);
  if (!bonds_->springs().empty())
    for (const auto& p : scene_.pore_spring_sets) dashpots_ |= p.damped();
  use_simd_kernels(true);
  use_lanes(8);
  sum_.assign(state_.size(), ElementSum<D>::zero());
  second_order_ = scene_.dashpots == Scene<D>::DashpotScheme::SecondOrder;
  if (second_order_) v_full_ = state_.v, omega_full_ = state_.omega;

  r_min_ = state_.size() ? *std::min_element(state_.radius.begin(), state_.radius.end()) : 0.0;
  skin_ = scene_.skin > 0 ? scene_.skin : automatic_skin(scene_);
  partial_.assign(threads_, StepPartial{});
  load_before_.resize(scene_.loads.size());
  rebuild_neighbors();
  compute_forces(true, nullptr);
  measure_walls(false);
  if (second_order_) {
    // The first step extrapolates from a force that has not changed yet.
    dv_prev_.resize(state_.size());
    dw_prev_.resize(state_.size());
    for (std::size_t i = 0; i < state_.size(); ++i) {
      const auto inc =
          law::increments<double, D>(sum_[i].force, sum_[i].moment, state_.inv_mass[i],
                                     state_.inv_inertia[i], scene_.gravity, 0.5 * scene_.dt);
      dv_prev_[i] = inc.dv;
      dw_prev_[i] = inc.dw;
    }
  }
  update_energy_totals();
  // A model at rest has a budget of round-off only: energies are judged against the
  // kinetic energy of every element moving one mean radius per critical time step.
  critical_ = critical_time_step(scene_, state_, bonds_->springs());
  const auto& crit = critical_;
  // A scene from a file: its dt above the critical step (x safety) is bad input, refused
  // here where the step is known, once (issue 33: it was computed twice at set-up).
  if (scene_.dt_origin && !scene_.force_dt && std::isfinite(crit.dt) &&
      scene_.dt > scene_.dt_safety * crit.dt) {
    std::ostringstream msg;
    msg << "dt = " << scene_.dt << " s is above the critical time step " << crit.dt
        << " s x safety " << scene_.dt_safety << " (" << crit.limited_by << ", lightest element "
        << crit.lightest_mass << " kg); lower it or set time.force_dt: true";
    throw ConfigError(scene_.dt_origin->file, scene_.dt_origin->mark, "time.dt", msg.str());
  }
  double mass = 0, r_sum = 0, energy_scale = 0;
  for (int i : mobile_) mass += state_.mass[i], r_sum += state_.radius[i];
  if (!mobile_.empty() && std::isfinite(crit.dt)) {
    const double speed = r_sum / static_cast<double>(mobile_.size()) / crit.dt;
    energy_scale = 0.5 * mass * speed * speed;
  }
  guard_.start(energy_, energy_scale);
}

template <int D>
void Simulation<D>::set_threads(int n) {
  threads_ = std::max(1, n);
  partial_.assign(threads_, StepPartial{});
  sinks_.clear();
  windows_stale_ = true;
  if (threads_ == 1) return;
  sinks_.resize(threads_);
  for (std::size_t q = 1; q < sinks_.size(); ++q)
    sinks_[q].sum.assign(state_.size(), ElementSum<D>::zero());
  for (auto& k : sinks_) k.walls.resize(scene_.planar_walls.size());
}

// Each thread's splits and window (ThreadSink), for the static chunks compute_forces()
// uses.
template <int D>
void Simulation<D>::update_windows() {
  windows_stale_ = false;
  const auto T = static_cast<std::size_t>(threads_);
  // The entries' type is the scene's contact model's.
  contacts_->visit([&](const auto& contacts) {
    const auto& entries = contacts.neighbors().entries();
    const auto& springs = bonds_->springs();
    std::size_t reach = 0;  // one past the last element the earlier threads touch
    for (std::size_t q = 0; q < T; ++q) {
      auto& k = sinks_[q];
      const std::size_t c0 = entries.size() * q / T, c1 = entries.size() * (q + 1) / T;
      const std::size_t p0 = springs.size() * q / T, p1 = springs.size() * (q + 1) / T;
      std::size_t lo = state_.size(), hi = 0, last = 0;
      auto take = [&](int i, int j, bool shared) {
        last = std::max(last, static_cast<std::size_t>(std::max(i, j)) + 1);
        if (!shared) return;
        lo = std::min(lo, static_cast<std::size_t>(std::min(i, j)));
        hi = std::max(hi, static_cast<std::size_t>(std::max(i, j)) + 1);
      };
      k.split = q == 0 ? c0 : c1;
      for (std::size_t e = c0; e < c1; ++e) {
        if (q > 0 && k.split == c1 && static_cast<std::size_t>(entries[e].i) >= reach) k.split = e;
        take(entries[e].i, entries[e].j, e < k.split);
      }
      k.spring_split = q == 0 ? p0 : p1;
      for (std::size_t e = p0; e < p1; ++e) {
        const auto& p = springs[e];
        const auto first = static_cast<std::size_t>(std::min(p.i, p.j));
        if (q > 0 && k.spring_split == p1 && first >= reach) k.spring_split = e;
        take(p.i, p.j, e < k.spring_split);
      }
      k.lo = std::min(lo, hi);
      k.hi = hi;
      reach = std::max(reach, last);
    }
  });
}

// f(lo, hi, thread) over [0, n) in static chunks, one per thread, in parallel.
template <int D>
template <class F>
void Simulation<D>::in_chunks(std::size_t n, F&& f) {
  if (threads_ == 1) {
    f(std::size_t{0}, n, 0);
    return;
  }
  const auto T = static_cast<std::size_t>(threads_);
#pragma omp parallel num_threads(threads_)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    f(n * t / T, n * (t + 1) / T, static_cast<int>(t));
  }
}

// f(i) for the mobile elements [lo, hi) of mobile_; a scene without wall elements (all
// mobile) runs the plain index loop, which the compiler keeps tighter.
template <int D>
template <class F>
void Simulation<D>::for_mobile(std::size_t lo, std::size_t hi, F&& f) const {
  if (all_mobile_) {
    for (std::size_t i = lo; i < hi; ++i) f(static_cast<int>(i));
  } else {
    const int* mobile = mobile_.data();
    for (std::size_t q = lo; q < hi; ++q) f(mobile[q]);
  }
}

// A load's share of the time cell that the force sampled now stands for in the kicks:
// [t - dt/2, t + dt/2] (only [0, dt/2] at t = 0). Weighting by it makes the impulse of a
// pulse exactly m a (t1 - t0), wherever its ends fall.
template <int D>
double Simulation<D>::load_weight(const Load<D>& load) const {
  const double dt = scene_.dt;
  const double lo = std::max(0.0, time_ - 0.5 * dt), hi = time_ + 0.5 * dt;
  const double overlap = std::min(hi, load.t1) - std::max(lo, load.t0);
  return overlap <= 0 ? 0.0 : std::min(1.0, overlap / (hi - lo));
}

// The Verlet list, and each planar wall's list of elements that can reach it before the
// next build (no element moves more than skin / 2 until then). Bonded pairs whose set
// turns element-springs off meet only through the pore-spring while it holds: they stay
// out of the list (a break asks for a rebuild).
template <int D>
void Simulation<D>::rebuild_neighbors() {
  contacts_->rebuild(context(), skin_, bonds_->bonded_only(scene_), mobile_);
  walls_.list_rebuilt();
  rebuild_pending_ = false;
  windows_stale_ = true;
}

// What the pair loops read of the step (pair_target.hpp).
template <int D>
PairContext<D> Simulation<D>::context() const {
  return {&scene_,
          &state_,
          second_order_ ? v_full_.data() : nullptr,
          second_order_ ? omega_full_.data() : nullptr,
          gap_screen_,
          r_min_,
          dashpots_,
          simd_,
          second_order_,
          lanes_,
          time_,
          steps_};
}

template <int D>
void Simulation<D>::compute_forces(bool energy, const Opening* next) {
  auto& s = state_;
  tally_ = SpringTally{};
  const std::size_t breaks_before = breaks_.size();
  DeepOverlap deep;
  const std::size_t n = s.size();
  const PairContext<D> c = context();
  // When every element is mobile, step_once's first pass has zeroed the sums (and the
  // constructor made them zero).
  const bool fill = !all_mobile_;
  std::fill(wall_loads_.begin(), wall_loads_.end(), WallLoad<D>{});
  if (threads_ == 1) {
    if (fill) std::fill(sum_.begin(), sum_.end(), ElementSum<D>::zero());
    const Target<D> t{sum_.data(), &tally_, &breaks_, &deep, measured_walls()};
    contacts_->between_elements(0, contacts_->pair_count(), t, energy, c);
    contacts_->with_walls(0, n, t, c);
    if (next == nullptr) {
      bonds_->forces(0, bonds_->springs().size(), t, energy, c);
    } else {
      // Before anything of the next step is done.
      if (deep.hit) stop_deep_overlap(deep.i, deep.j, deep.overlap);
      // The bonds a block of elements at a time; then the block's first pass of the next
      // step, while its sums, centres and rotations are still in cache. Every spring has
      // i < j, so once the springs of the elements before the block's end are done, no
      // spring is left to load those elements.
      auto& p = partial_[0];
      p.closing = p.lost = p.step2 = p.disp2 = 0;
      const auto& blocks = bonds_->blocks();
      constexpr std::size_t kBlock = Bonds<D>::kOpenBlock;
      for (std::size_t b = 0; b + 1 < blocks.size(); ++b) {
        bonds_->forces(blocks[b], blocks[b + 1], t, energy, c);
        open_elements(b * kBlock, std::min(n, (b + 1) * kBlock), *next, p);
      }
    }
  } else {
    const auto T = static_cast<std::size_t>(threads_);
    if (windows_stale_) update_windows();
#pragma omp parallel num_threads(threads_)
    {
      const auto id = static_cast<std::size_t>(omp_get_thread_num());
      auto& k = sinks_[id];
      auto chunk = [&](std::size_t m) { return std::pair{m * id / T, m * (id + 1) / T}; };
      const auto [e0, e1] = chunk(n);
      if (fill) std::fill(sum_.begin() + e0, sum_.begin() + e1, ElementSum<D>::zero());
      if (id > 0) std::fill(k.sum.begin() + k.lo, k.sum.begin() + k.hi, ElementSum<D>::zero());
      k.tally = SpringTally{};
      k.breaks.clear();
      k.deep = DeepOverlap{};
      std::fill(k.walls.begin(), k.walls.end(), WallLoad<D>{});
      WallLoad<D>* loads = walls_.empty() ? nullptr : k.walls.data();
      const Target<D> own{sum_.data(), &k.tally, &k.breaks, &k.deep, loads};
      const Target<D> shared{id > 0 ? k.sum.data() : sum_.data(), &k.tally, &k.breaks, &k.deep,
                             loads};
#pragma omp barrier
      // In entry and spring order: the shared part, then the thread's own.
      const auto [c0, c1] = chunk(contacts_->pair_count());
      contacts_->between_elements(c0, k.split, shared, energy, c);
      contacts_->between_elements(k.split, c1, own, energy, c);
      const auto [p0, p1] = chunk(bonds_->springs().size());
      bonds_->forces(p0, k.spring_split, shared, energy, c);
      bonds_->forces(k.spring_split, p1, own, energy, c);
#pragma omp barrier
      // For this thread's chunk of the elements: the shared parts into sum_, in thread
      // order (a few rows of elements each), then the planar walls.
      for (std::size_t q = 1; q < T; ++q)
        for (std::size_t i = std::max(sinks_[q].lo, e0); i < std::min(sinks_[q].hi, e1); ++i) {
          const auto& add = sinks_[q].sum[i];
          sum_[i].force += add.force;
          sum_[i].moment += add.moment;
          sum_[i].dashpot_force += add.dashpot_force;
          sum_[i].dashpot_moment += add.dashpot_moment;
        }
      contacts_->with_walls(e0, e1, own, c);
    }
    // Tallies and breaks in thread order: the breaks come out in spring order, as with
    // one thread.
    for (auto& k : sinks_) {
      tally_.elastic_element += k.tally.elastic_element;
      tally_.elastic_pore += k.tally.elastic_pore;
      tally_.dissipated += k.tally.dissipated;
      tally_.couples.add(k.tally.couples);
      breaks_.insert(breaks_.end(), k.breaks.begin(), k.breaks.end());
      for (std::size_t w = 0; w < wall_loads_.size(); ++w) wall_loads_[w].add(k.walls[w]);
      if (k.deep.hit && !deep.hit) deep = k.deep;
    }
  }
  if (deep.hit) stop_deep_overlap(deep.i, deep.j, deep.overlap);
  // A broken bond of a set without element-springs: the pair may touch from now on.
  if (bonds_->without_contacts())
    for (std::size_t b = breaks_before; b < breaks_.size(); ++b)
      rebuild_pending_ |= !scene_.pore_spring_sets[breaks_[b].set].element_springs;

  // Body forces of eq. (3); gravity is added in the kicks, as an acceleration.
  for (std::size_t l = 0; l < scene_.loads.size(); ++l) {
    const double w = load_weight(scene_.loads[l]);
    if (w == 0) continue;
    const Vec<D> a = w * scene_.loads[l].acceleration;
    for (int i : load_members_[l]) sum_[i].force += s.mass[i] * a;
  }
}

template <int D>
void Simulation<D>::advance(std::int64_t n) {
  for (std::int64_t k = 1; k <= n; ++k) {
    const bool check = (steps_ + 1) % scene_.check_every == 0;
    step_once(check || k == n, check);
  }
}

// One velocity-Verlet step: (damp, kick) half, drift, forces, (kick, damp) half. Unless
// `whole`, the closing half is left pending and done at the start of the next step's
// pass over the elements: the same operations in the same order as step by step, so the
// results are identical, for one pass over the elements fewer. Energies are summed, and
// the balance checked, only on `whole` steps; `check` steps also sample the budget.
// The kicks and the damping of one element, from the step's constants (step_once's
// passes). They read and write through plain pointers, so that nothing is reloaded per
// element.
template <int D>
struct Simulation<D>::Kicks {
  const double *mass, *inv_mass, *inv_inertia, *radius;
  const ElementSum<D>* sum;
  Vec<D> g;
  double half, fv, fw;
  bool dashpots;
  // The element step's parts (element_step.hpp) for element i: the damping (the kinetic
  // energy it took), the increments of a half-kick, and a half-kick (the kinetic energy
  // its dashpot forces take out).
  double damp(int i, Vec<D>& vi, Spin<D>& wi) const {
    return law::damp<double, D>(vi, wi, mass[i], Dim<D>::inertia(mass[i], radius[i]), fv, fw);
  }
  law::Increments<double, D> increments(int i) const {
    return law::increments<double, D>(sum[i].force, sum[i].moment, inv_mass[i], inv_inertia[i], g,
                                      half);
  }
  double kick(int i, Vec<D>& vi, Spin<D>& wi, const law::Increments<double, D>& dvw) const {
    return law::kick<double, D>(vi, wi, dvw, sum[i].dashpot_force, sum[i].dashpot_moment, half,
                                dashpots);
  }
};

template <int D>
typename Simulation<D>::Kicks Simulation<D>::kicks() const {
  const auto& s = state_;
  const double half = 0.5 * scene_.dt;
  return {s.mass.data(),
          s.inv_mass.data(),
          s.inv_inertia.data(),
          s.radius.data(),
          sum_.data(),
          scene_.gravity,
          half,
          std::exp(-scene_.damping_translational * half),
          std::exp(-scene_.damping_rotational * half),
          dashpots_};
}

// The step's first pass over the mobile elements [lo, hi): (the last step's closing
// half-kick, then) damping, half-kick and drift, each element's velocities loaded and
// stored once; the sums are zeroed for the coming force evaluation. Adds to p in element
// order, so that a pass in pieces gives the bits of one pass. `flatten`: everything
// called in the loop is inlined (the prediction makes the body too big for GCC's own
// limit, and a call per element reloads every pointer). Not under AddressSanitizer, where
// speed is not the point: there the instrumented, flattened instances took GCC over five
// minutes to compile, most of the sanitizer build (inlining moves no bit: no contraction
// into FMA without -mfma).
#if defined(__SANITIZE_ADDRESS__)
#define EDEM_FLATTEN
#else
#define EDEM_FLATTEN __attribute__((flatten))
#endif
template <int D>
template <bool Close, bool Damped, bool Predict>
EDEM_FLATTEN void Simulation<D>::open_elements(std::size_t lo, std::size_t hi, StepPartial& p) {
  auto& s = state_;
  const Kicks k = kicks();
  const double dt = scene_.dt;
  const Vec<D>* x0 = contacts_->positions_at_build().data();
  Vec<D>* x = s.x.data();
  Vec<D>* v = s.v.data();
  Spin<D>* omega = s.omega.data();
  Rotation<D>* rotation = s.rotation.data();
  Vec<D>* __restrict v_full = v_full_.data();
  Spin<D>* __restrict omega_full = omega_full_.data();
  Vec<D>* __restrict dv_prev = dv_prev_.data();
  Spin<D>* __restrict dw_prev = dw_prev_.data();
  // The sums, read for the last time this step, are zeroed here for the coming force
  // evaluation (every element is mobile, so this pass reaches them all): one pass over
  // them fewer than a separate fill.
  ElementSum<D>* __restrict clear = all_mobile_ ? sum_.data() : nullptr;
  double closing = p.closing, lost = p.lost, step2 = p.step2, disp2 = p.disp2;
  auto element = [&](int i) {
    Vec<D> vi = v[i];
    Spin<D> wi = omega[i];
    const auto dvw = k.increments(i);
    if constexpr (Close) {
      closing += k.kick(i, vi, wi, dvw);
      if constexpr (Damped) closing += k.damp(i, vi, wi);
    }
    if constexpr (Damped) lost += k.damp(i, vi, wi);
    lost += k.kick(i, vi, wi, dvw);
    v[i] = vi;
    omega[i] = wi;
    if (clear) clear[i] = ElementSum<D>::zero();
    if constexpr (Predict) {
      // The second-order scheme's dashpot velocities at the new whole step, predicted
      // from the half-step ones: v + dt/2 (2 a_n - a_(n-1)) (the force extrapolated over
      // the half step: an error O(dt^2) smaller than v + dt/2 a_n's), damped as the
      // closing half of the step damps. dvw is dt/2 (a_n + g) and dv_prev the last
      // step's, so the prediction is v + 2 dv_n - dv_(n-1). Here, in the drift loop, it
      // reuses its loads.
      v_full[i] = k.fv * (vi + 2.0 * dvw.dv - dv_prev[i]);
      omega_full[i] = k.fw * (wi + 2.0 * dvw.dw - dw_prev[i]);
      dv_prev[i] = dvw.dv;
      dw_prev[i] = dvw.dw;
    }
    law::drift<double, D>(x[i], rotation[i], vi, wi, x0[i], dt, step2, disp2);
  };
  std::size_t from = lo;
  if constexpr (D == 3 && !Damped && !Predict) {
    // A group of 4 or 8 at a time (simd/kernels.hpp): the same operations and sums in the
    // same order. A group with a turn beyond the quaternion step's series goes element by
    // element.
    if (simd_ && all_mobile_) {
      static_assert(sizeof(Rotation<3>) == 32 && sizeof(Vec<3>) == 24);
      simd::ElementPass3 pass;
      pass.x = x->data(), pass.v = v->data(), pass.omega = omega->data();
      pass.rotation = rotation->coeffs().data(), pass.sum = sum_.data();
      pass.x_at_build = x0->data(), pass.inv_mass = k.inv_mass, pass.inv_inertia = k.inv_inertia;
      pass.g[0] = k.g.x(), pass.g[1] = k.g.y(), pass.g[2] = k.g.z();
      pass.half = k.half, pass.dt = dt;
      pass.close = Close, pass.dashpots = k.dashpots;
      const auto W = static_cast<std::size_t>(lanes_);
      const std::size_t end = lo + (hi - lo) / W * W;
      while (from < end) {
        pass.closing = closing, pass.lost = lost, pass.step2 = step2, pass.disp2 = disp2;
        from = W == 8 ? simd::open_elements_3d_avx512(from, end, pass)
                      : simd::open_elements_3d_avx2(from, end, pass);
        closing = pass.closing, lost = pass.lost, step2 = pass.step2, disp2 = pass.disp2;
        if (from == end) break;
        for (std::size_t q = from; q < from + W; ++q) element(static_cast<int>(q));
        from += W;
      }
    }
  }
  for_mobile(from, hi, element);
  p.closing = closing, p.lost = lost, p.step2 = step2, p.disp2 = disp2;
}

// The eight instances, so that no test runs per element.
template <int D>
void Simulation<D>::open_elements(std::size_t lo, std::size_t hi, const Opening& o,
                                  StepPartial& p) {
  auto run = [&](auto close, auto damped) {
    o.predict ? open_elements<decltype(close)::value, decltype(damped)::value, true>(lo, hi, p)
              : open_elements<decltype(close)::value, decltype(damped)::value, false>(lo, hi, p);
  };
  if (o.close)
    o.damped ? run(std::true_type{}, std::true_type{}) : run(std::true_type{}, std::false_type{});
  else
    o.damped ? run(std::false_type{}, std::true_type{}) : run(std::false_type{}, std::false_type{});
}

// One velocity-Verlet step: (damp, kick) half, drift, forces, (kick, damp) half. Unless
// `whole`, the closing half is left pending and done in the next step's first pass over
// the elements: the same operations in the same order as step by step, so the results
// are identical, for one pass over the elements fewer. With one thread that pass is made
// inside this step's bond loop (compute_forces), element by element once no pore-spring
// is left to load it. Energies are summed, and the balance checked, only on `whole`
// steps; `check` steps also sample the budget.
template <int D>
void Simulation<D>::step_once(bool whole, bool check) {
  auto& s = state_;
  const double dt = scene_.dt;

  // Work of the external loads by the trapezoid rule over this step's displacement.
  for (std::size_t l = 0; l < scene_.loads.size(); ++l)
    load_before_[l] = load_weight(scene_.loads[l]) * scene_.loads[l].acceleration;

  const bool damped = scene_.damping_translational > 0 || scene_.damping_rotational > 0;
  // Each pass works on its own elements; sums and maxima go through per-thread slots
  // combined in thread order, so results do not depend on scheduling.
  if (!opened_)
    in_chunks(mobile_.size(), [&](std::size_t lo, std::size_t hi, int t) {
      auto& p = partial_[t];
      p.closing = p.lost = p.step2 = p.disp2 = 0;
      open_elements(lo, hi, Opening{pending_close_, damped, second_order_}, p);
    });
  opened_ = false;
  // Dissipation is booked in the order step-by-step stepping books it.
  if (pending_close_)
    for (const auto& p : partial_) energy_.dissipated += p.closing;
  pending_close_ = false;
  double step2 = 0;  // largest displacement this step, squared
  for (const auto& p : partial_) {
    energy_.dissipated += p.lost;
    step2 = std::max(step2, p.step2);
    max_disp2_ = std::max(max_disp2_, p.disp2);
  }
  if (!walls_.empty()) {
    // The walls' drift, at their velocities over the same time cell.
    const auto moved = walls_.move(scene_, state_, time_, dt, steps_ + 1);
    step2 = std::max(step2, moved.step2);
    max_disp2_ = std::max(max_disp2_, moved.since_build2);
  }
  time_ = static_cast<double>(steps_ + 1) * dt;
  ++steps_;
  // An element that moves more than half the smallest radius in one step can pass
  // through another without ever overlapping it (tunnelling): stop rather than miss it.
  if (step2 > 0.25 * r_min_ * r_min_) {
    std::ostringstream msg;
    msg << "unstable: an element moved " << std::sqrt(step2) << " m in one step at t = " << time_
        << " s (step " << steps_ << "), more than " << 0.5 * r_min_
        << " m, half the smallest radius (" << r_min_
        << " m): contacts could be missed; reduce time.dt";
    throw StabilityError(msg.str());
  }

  for (std::size_t l = 0; l < scene_.loads.size(); ++l) {
    const auto& load = scene_.loads[l];
    const Vec<D> a_after = load_weight(load) * load.acceleration;
    Vec<D> m_dx = Vec<D>::Zero();
    for (int i : load_members_[l]) m_dx += s.mass[i] * dt * s.v[i];
    energy_.external_work += 0.5 * (load_before_[l] + a_after).dot(m_dx);
  }

  if (max_disp2_ > contacts_->rebuild_threshold2() || rebuild_pending_) {
    rebuild_neighbors();
    max_disp2_ = 0;
  }
  // Pairs within one step's largest displacement (x 1.5) of touching can be in contact
  // for part of the coming time cell (second-order scheme).
  gap_screen_ = 1.5 * std::sqrt(step2);
  // The next step's first pass inside this one's bond loop: one thread, a step that
  // leaves its closing half pending, and nothing added to the sums after the bonds.
  const bool fuse = !whole && threads_ == 1 && all_mobile_ && scene_.loads.empty() &&
                    walls_.empty() && !second_order_ && !bonds_->blocks().empty();
  const Opening next{true, damped, false};
  compute_forces(whole, fuse ? &next : nullptr);
  measure_walls(true);
  energy_.dissipated += tally_.dissipated;
  energy_.dissipated_rolling += tally_.couples.rolling;
  energy_.dissipated_twisting += tally_.couples.twisting;
  if (!whole) {
    pending_close_ = true;
    opened_ = fuse;
    return;
  }

  // Kick, and the energies at the new whole step in the same pass.
  in_chunks(mobile_.size(), [&](std::size_t lo, std::size_t hi, int t) {
    const Kicks k = kicks();  // local: its values stay in registers
    double lost = 0, kt = 0, kr = 0, pg = 0;
    const Vec<D>* x = s.x.data();
    Vec<D>* v = s.v.data();
    Spin<D>* omega = s.omega.data();
    for_mobile(lo, hi, [&](int i) {
      Vec<D> vi = v[i];
      Spin<D> wi = omega[i];
      lost += k.kick(i, vi, wi, k.increments(i));
      if (damped) lost += k.damp(i, vi, wi);
      v[i] = vi;
      omega[i] = wi;
      const double m = k.mass[i];
      kt += 0.5 * m * vi.squaredNorm();
      kr += 0.5 * Dim<D>::inertia(m, k.radius[i]) * spin_dot(wi, wi);
      pg -= m * k.g.dot(x[i]);
    });
    partial_[t].lost = lost;
    partial_[t].energy = {kt, kr, pg};
  });
  for (const auto& p : partial_) energy_.dissipated += p.lost;
  set_energy_totals();
  guard_.check(energy_, scene_.energy_growth, check, time_, steps_);
}

template <int D>
void Simulation<D>::measure_walls(bool book) {
  if (walls_.empty()) return;
  walls_.measure(
      wall_loads_, sum_.data(),
      [&](int w) { return contacts_->touching_stiffness(walls_.members_mask(w), context()); },
      energy_, book);
}

template <int D>
void Simulation<D>::update_energy_totals() {
  const auto& s = state_;
  in_chunks(mobile_.size(), [&](std::size_t lo, std::size_t hi, int t) {
    double kt = 0, kr = 0, pg = 0;
    for (std::size_t q = lo; q < hi; ++q) {
      const int i = mobile_[q];
      const double m = s.mass[i];
      kt += 0.5 * m * s.v[i].squaredNorm();
      kr += 0.5 * Dim<D>::inertia(m, s.radius[i]) * spin_dot(s.omega[i], s.omega[i]);
      pg -= m * scene_.gravity.dot(s.x[i]);
    }
    partial_[t].energy = {kt, kr, pg};
  });
  set_energy_totals();
}

// Kinetic and gravitational energy from per-thread partial sums (in thread order), the
// elastic energies from the last force evaluation.
template <int D>
void Simulation<D>::set_energy_totals() {
  double kt = 0, kr = 0, pg = 0;
  for (const auto& p : partial_) kt += p.energy[0], kr += p.energy[1], pg += p.energy[2];
  energy_.kinetic_translational = kt;
  energy_.kinetic_rotational = kr;
  energy_.gravitational = pg;
  energy_.elastic_element = tally_.elastic_element;
  energy_.elastic_pore = tally_.elastic_pore;
}

template <int D>
double Simulation<D>::balance_error() const {
  return guard_.balance_error(energy_);
}

template <int D>
void Simulation<D>::stop_deep_overlap(int i, int j, double overlap) const {
  const auto& s = state_;
  std::ostringstream msg;
  msg << "unstable: element " << s.id[i] << " overlaps "
      << (j >= 0 ? "element " + std::to_string(s.id[j]) : std::string("a planar wall")) << " by "
      << overlap << " m at t = " << time_ << " s (step " << steps_ << "), more than "
      << scene_.max_overlap << " of the smaller radius (stability.max_overlap): the impact is "
      << "too fast for the element-spring; reduce time.dt or raise k_en";
  throw StabilityError(msg.str());
}

template <int D>
std::vector<PairForce<D>> Simulation<D>::pair_forces() const {
  std::vector<PairForce<D>> out;
  out.reserve(contacts().pair_count() + bonds_->springs().size());  // walls beyond
  contacts_->pair_forces(context(), out);
  bonds_->pair_forces(context(), out);
  return out;
}

template <int D>
std::vector<typename Bonds<D>::Output> Simulation<D>::pore_spring_forces() const {
  return bonds_->outputs(context());
}

template <int D>
const HugeVector<PoreSpring<D>>& Simulation<D>::pore_springs() const {
  return bonds_->springs();
}

template <int D>
const Contacts<D>& Simulation<D>::contacts() const {
  return *contacts_;
}

template <int D>
void Simulation<D>::use_reference_bond_law(bool on) {
  bonds_->use_reference_law(on, scene_);
}

template <int D>
void Simulation<D>::use_simd_kernels(bool on) {
  simd_ = on && simd::avx2_available();
}

template <int D>
void Simulation<D>::use_lanes(int lanes) {
  lanes_ = D == 3 && lanes >= 8 && simd::avx512_available() ? 8 : 4;
}

template <int D>
double Simulation<D>::max_speed() const {
  double v2 = 0;
  for (int i : mobile_) v2 = std::max(v2, state_.v[i].squaredNorm());
  return std::sqrt(v2);
}

template <int D>
double Simulation<D>::moving_fraction(double speed) const {
  if (mobile_.empty()) return 0;
  std::size_t moving = 0;
  for (int i : mobile_) moving += state_.v[i].squaredNorm() > speed * speed;
  return static_cast<double>(moving) / static_cast<double>(mobile_.size());
}

template <int D>
std::size_t Simulation<D>::memory_bytes() const {
  const auto& s = state_;
  std::size_t b = bytes_held(s.x) + bytes_held(s.v) + bytes_held(sum_) + bytes_held(s.rotation) +
                  bytes_held(s.omega) + bytes_held(s.radius) + bytes_held(s.mass) +
                  bytes_held(s.inv_mass) + bytes_held(s.inv_inertia) + bytes_held(s.material) +
                  bytes_held(s.group) + bytes_held(s.cde) + bytes_held(s.wall) + bytes_held(s.id);
  b += contacts_->memory_bytes() + bonds_->memory_bytes();
  b += bytes_held(breaks_) + bytes_held(mobile_) + bytes_held(input_order_);
  for (const auto& m : load_members_) b += bytes_held(m);
  return b;
}

template <int D>
void Simulation<D>::save(CheckpointWriter& out) const {
  const auto& s = state_;
  out.vec(input_order_);
  out.vec(s.x);
  out.vec(s.v);
  out.vec(s.rotation);
  out.vec(s.omega);
  bonds_->save(out);
  out.vec(breaks_);
  contacts_->save(out);
  out.vec(sum_);
  out.vec(dv_prev_);
  out.vec(dw_prev_);
  out.pod(max_disp2_);
  out.pod(rebuild_pending_);
  out.pod(time_);
  out.pod(steps_);
  out.pod(energy_);
  out.pod(tally_);
  guard_.save(out);
  walls_.save(out);
}

template <int D>
void Simulation<D>::restore(CheckpointReader& in) {
  auto& s = state_;
  const std::size_t n = s.size();
  auto exact = [&](auto& v, std::size_t size) {
    in.vec(v, size);
    if (v.size() != size) throw std::runtime_error("checkpoint does not match the scene");
  };
  std::vector<int> order;
  in.vec(order, n);
  if (order != input_order_)
    throw std::runtime_error(
        "checkpoint's elements are in another order than this set-up's (renumbered from "
        "another element count: EDEM_RENUMBER_FROM?)");
  exact(s.x, n);
  exact(s.v, n);
  exact(s.rotation, n);
  exact(s.omega, n);
  bonds_->restore(in);
  in.vec(breaks_, bonds_->springs().size());
  contacts_->restore(in, n);
  windows_stale_ = true;
  exact(sum_, n);
  exact(dv_prev_, dv_prev_.size());
  exact(dw_prev_, dw_prev_.size());
  in.pod(max_disp2_);
  in.pod(rebuild_pending_);
  in.pod(time_);
  in.pod(steps_);
  in.pod(energy_);
  in.pod(tally_);
  guard_.restore(in);
  walls_.restore(in, scene_);
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace edem
