// The step loop of Fig. 6, the only place that knows the order: detect contacts ->
// element-spring forces -> pore-spring forces and fracture checks -> sum forces and
// moments with gravity, loads and damping -> integrate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/huge_pages.hpp"
#include "core/state.hpp"
#include "engine/bonds.hpp"
#include "engine/contacts.hpp"
#include "engine/element_sum.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/stability_guard.hpp"
#include "engine/walls.hpp"
#include "model/critical_step.hpp"
#include "model/energy.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem {

template <int D>
class Simulation {
 public:
  explicit Simulation(Scene<D> scene);

  // n explicit steps of size scene().dt (n >= 1), with the energy balance checked every
  // stability.check_every steps and after the last. Throws StabilityError when the state
  // turns non-finite, energy appears from nowhere, or a contact goes too deep. In
  // between the state is mid-step; on return it is at a whole step.
  void advance(std::int64_t n);
  void step() { advance(1); }

  // Threads for the force and integration loops. Results are identical for a given
  // count (static chunks, reductions in thread order); sums differ in their last bits
  // between counts.
  void set_threads(int n);
  int threads() const { return threads_; }
  // Every pore-spring through the reference law (pore_spring_evaluate), none through the
  // short kernel: for the tests that hold the kernel to the law, bit for bit.
  void use_reference_bond_law(bool on);
  // The vector loops (four pairs a lane each, AVX2) where the processor has them; off,
  // the scalar ones. Both give the same bits: the tests hold them to each other.
  void use_simd_kernels(bool on);
  bool simd_kernels() const { return simd_; }
  // The 3-D loops' lanes with the vector loops: 8 where the processor has AVX-512 (the
  // default there), else 4; use_lanes(4) keeps the AVX2 loops (the same bits: tests and
  // benchmarks compare the two). 2-D loops run on 4 lanes.
  void use_lanes(int lanes);
  int lanes() const { return simd_ ? lanes_ : 1; }

  // The scene as set up: from Scene::renumber_from elements on, its elements in cell
  // order (cell_order, setup.hpp); state(), the pore-springs and the pair lists index
  // that order. input_order() gives, for each element of the scene as given, its index
  // here (empty: the scene's own order), so that outputs list elements as given.
  const Scene<D>& scene() const { return scene_; }
  const std::vector<int>& input_order() const { return input_order_; }
  // The critical step of the set-up system (assembled bound and pair estimate).
  const CriticalStep& critical_step() const { return critical_; }
  const State<D>& state() const { return state_; }
  State<D>& state() { return state_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const EnergyLedger& energy() const { return energy_; }
  // Energy balance residual relative to the energy budget of the run so far.
  double balance_error() const;
  const HugeVector<PoreSpring<D>>& pore_springs() const;
  const std::vector<BreakEvent>& breaks() const { return breaks_; }
  // The element-springs: their Verlet list's size (pair_count) and builds (builds).
  const Contacts<D>& contacts() const;
  double skin() const { return skin_; }
  // The moving walls (moving_walls): what each is doing now.
  const Walls<D>& walls() const { return walls_; }
  double max_speed() const;
  // The share of the mobile elements moving faster than `speed` (time.stop_at_rest).
  double moving_fraction(double speed) const;
  // Every force between pairs now: element-springs at contacts (elements and planar walls)
  // and intact pore-springs. Reads the state only (the histories are not advanced).
  std::vector<PairForce<D>> pair_forces() const;
  // Each pore-spring's force now (bonds.hpp), for the ParaView files.
  std::vector<typename Bonds<D>::Output> pore_spring_forces() const;
  // Bytes the run holds: element arrays, neighbour list, pore-springs, histories.
  std::size_t memory_bytes() const;

  // The dynamic state (everything step() reads that the scene does not fix), for
  // checkpoints. restore() expects a Simulation made from the same scene.
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in);

 private:
  // A thread's share of the pair loops. The entries and springs are sorted by element and
  // each thread has a contiguous share, so the pairs of thread q whose first element lies
  // beyond every element an earlier thread touches (from entry `split`, spring
  // `spring_split` on) write into sum_ itself: no other thread writes there. Only the
  // pairs before the split, near the boundary with the earlier threads, go into the
  // thread's own array, whose window [lo, hi) is zeroed and added to sum_ after the loops,
  // in thread order. Thread 0 writes everything into sum_. Then each thread adds the
  // windows and takes the planar walls for its chunk of the elements: a wall's elements
  // (a floor's bottom layer) lie all along the index range, and were they loaded during the
  // pair loops every later thread's window would span nearly its whole share.
  struct ThreadSink {
    std::vector<ElementSum<D>> sum;
    SpringTally tally;
    std::vector<BreakEvent> breaks;
    DeepOverlap deep;
    std::vector<WallLoad<D>> walls;
    std::size_t split = 0, spring_split = 0;
    std::size_t lo = 0, hi = 0;
  };
  void update_windows();
  // Per-thread partial results of the integration loops, combined in thread order.
  struct StepPartial {
    double closing = 0;                     // dissipated by the last step's closing half-kick
    double lost = 0, step2 = 0, disp2 = 0;  // dissipated; largest step and drift, squared
    std::array<double, 3> energy{};         // kinetic (translational, rotational), gravity
  };
  // The step's first pass over the elements (step_once), in pieces: what it does.
  struct Opening {
    bool close;    // the last step's closing half-kick first
    bool damped;   // mass-proportional damping
    bool predict;  // the second-order scheme's full-step velocities
  };
  struct Kicks;
  Kicks kicks() const;
  void open_elements(std::size_t lo, std::size_t hi, const Opening& o, StepPartial& p);
  template <bool Close, bool Damped, bool Predict>
  void open_elements(std::size_t lo, std::size_t hi, StepPartial& p);
  template <class F>
  void in_chunks(std::size_t n, F&& f);
  template <class F>
  void for_mobile(std::size_t lo, std::size_t hi, F&& f) const;

  void step_once(bool whole, bool check);
  // The forces of the current state into sum_. With `next`, the next step's first pass
  // is made too, block by block inside the bond loop (one thread only).
  void compute_forces(bool energy, const Opening* next);
  void rebuild_neighbors();
  // The moving walls' forces from the evaluation just made, and their work (`book`).
  void measure_walls(bool book);
  // Where the pair loops put the planar walls' loads: only a scene with moving walls
  // reads them, so the others skip the sums.
  WallLoad<D>* measured_walls() { return walls_.empty() ? nullptr : wall_loads_.data(); }
  PairContext<D> context() const;
  double load_weight(const Load<D>& load) const;
  void update_energy_totals();
  void set_energy_totals();
  [[noreturn]] void stop_deep_overlap(int i, int j, double overlap) const;

  Scene<D> scene_;
  std::vector<int> input_order_;
  State<D> state_;
  CriticalStep critical_;
  int threads_ = 1;
  std::vector<ThreadSink> sinks_;     // one per thread when threads_ > 1
  std::vector<StepPartial> partial_;  // one per thread, reused every step
  std::vector<Vec<D>> load_before_;   // each load's acceleration at the step's start
  std::vector<BreakEvent> breaks_;
  // The element-springs and the pore-springs (made once the state is).
  std::optional<Contacts<D>> contacts_;
  std::optional<Bonds<D>> bonds_;
  std::vector<std::vector<int>> load_members_;
  Walls<D> walls_;
  std::vector<WallLoad<D>> wall_loads_;  // per planar wall, from the last force evaluation
  std::vector<int> mobile_;              // indices of the elements that move
  bool all_mobile_ = false;              // no wall elements: mobile_[q] == q
  // Scenes with dashpots book their work exactly in the kicks (see step()); without,
  // the dashpot shares stay zero and are never read.
  bool dashpots_ = false;
  HugeVector<ElementSum<D>> sum_;  // per element: force, moment and their dashpot shares
  // The second-order dashpot scheme (Scene::DashpotScheme): velocities predicted at the
  // full step for the dashpots (made in step_once's drift loop), and the gap within which
  // a pair may touch during the step's time cell.
  bool second_order_ = false;
  HugeVector<Vec<D>> v_full_;
  HugeVector<Spin<D>> omega_full_;
  HugeVector<Vec<D>> dv_prev_;  // the last step's half-kick increments, dt/2 (a + g)
  HugeVector<Spin<D>> dw_prev_;
  double gap_screen_ = 0;
  double skin_ = 0;
  double max_disp2_ = 0;  // since the last neighbour-list build
  bool opened_ = false;   // the step's first pass was made in the last step's bond loop
  int lanes_ = 4;
  bool simd_ = false;  // the vector loops (engine/simd/kernels.hpp), where the processor has them
  bool windows_stale_ = true;  // the threads' windows, after a rebuild, restore or set_threads
  bool rebuild_pending_ = false;
  double r_min_ = 0;  // smallest element radius: the tunnelling and overlap scale
  // The last step's closing half-kick is still to do (only inside advance()).
  bool pending_close_ = false;

  double time_ = 0;
  std::int64_t steps_ = 0;
  EnergyLedger energy_;
  SpringTally tally_;
  StabilityGuard guard_;
};

}  // namespace edem
