// The step loop of Fig. 6, the only place that knows the order: detect contacts ->
// element-spring forces -> pore-spring forces and fracture checks -> sum forces and
// moments with gravity, loads and damping -> integrate.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/huge_pages.hpp"
#include "core/state.hpp"
#include "engine/element_sum.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/stability_guard.hpp"
#include "model/critical_step.hpp"
#include "model/energy.hpp"
#include "model/laws/bond/pore_spring_2d.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem::simd {
template <int D>
struct ContactInputs;  // the vector contact loops' inputs (engine/simd/kernels.hpp)
}  // namespace edem::simd

namespace edem {

// One force between a pair at the current state, for outputs (contacts.csv, force
// chains): an element-spring at a contact (with another element or a planar wall) or an
// intact pore-spring. Normal force compression positive, dashpots included.
template <int D>
struct PairForce {
  enum class Kind { ElementSpring, PlanarWall, PoreSpring };
  Kind kind = Kind::ElementSpring;
  int i = 0;
  int j = 0;                      // element index; for a planar wall, the wall's index
  Vec<D> point = Vec<D>::Zero();  // where the force acts
  double fn = 0, ft = 0;          // normal (compression positive), tangential magnitude, N
};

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

  const Scene<D>& scene() const { return scene_; }
  // The critical step of the set-up system (assembled bound and pair estimate).
  const CriticalStep& critical_step() const { return critical_; }
  const State<D>& state() const { return state_; }
  State<D>& state() { return state_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const EnergyLedger& energy() const { return energy_; }
  // Energy balance residual relative to the energy budget of the run so far.
  double balance_error() const;
  const HugeVector<PoreSpring<D>>& pore_springs() const { return springs_; }
  const std::vector<BreakEvent>& breaks() const { return breaks_; }
  const NeighborList<D>& neighbors() const { return neighbors_; }
  double skin() const { return skin_; }
  double max_speed() const;
  // Every force between pairs now: element-springs at contacts (elements and planar walls)
  // and intact pore-springs. Reads the state only (the histories are not advanced).
  std::vector<PairForce<D>> pair_forces() const;
  // Bytes the run holds: element arrays, neighbour list, pore-springs, histories.
  std::size_t memory_bytes() const;

  // The dynamic state (everything step() reads that the scene does not fix), for
  // checkpoints. restore() expects a Simulation made from the same scene.
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in);

 private:
  // Where a thread's pair loops put their forces (the state itself with one thread).
  struct DeepOverlap {
    bool hit = false;
    int i = 0, j = 0;
    double overlap = 0;
  };
  struct Target {
    ElementSum<D>* sum;
    SpringTally* tally;
    std::vector<BreakEvent>* breaks;
    DeepOverlap* deep;
  };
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
  void contacts(std::size_t lo, std::size_t hi, const Target& t, bool energy);
  template <bool Energy, bool OneLaw, bool SecondOrder>
  void contacts(std::size_t lo, std::size_t hi, const Target& t);
  template <bool Energy, bool OneLaw>
  void contacts_3d(std::size_t lo, std::size_t hi, const Target& t);
  void wall_contacts(std::size_t e0, std::size_t e1, const Target& t);
  void rebuild_neighbors();
  void pore_springs(std::size_t lo, std::size_t hi, const Target& t, bool energy);
  template <bool Energy, bool OneSet>
  void pore_springs(std::size_t lo, std::size_t hi, const Target& t);
  template <bool Energy>
  void pore_spring_reference(std::size_t k, double turn, const Target& t, SpringTally& tally);
  void contacts_avx2(std::size_t lo, std::size_t hi, const Target& t, bool energy, bool one_law);
  void contact_inputs(simd::ContactInputs<D>& in, const Target& t, bool energy, bool one_law);
  void pore_springs_scalar(std::size_t lo, std::size_t hi, const Target& t, bool energy,
                           bool one_set);
  void pore_springs_avx2(std::size_t lo, std::size_t hi, const Target& t, bool energy,
                         bool one_set);
  [[gnu::always_inline]] inline void apply_pair(const Target& t, int i, int j,
                                                const PairFrame<D>& f, const Vec<D>& on_i);
  [[gnu::always_inline]] inline void apply_dashpot(const Target& t, int i, int j,
                                                   const PairFrame<D>& f, const Vec<D>& on_i);
  double load_weight(const Load<D>& load) const;
  void update_energy_totals();
  void set_energy_totals();
  [[noreturn]] void stop_deep_overlap(int i, int j, double overlap) const;

  Scene<D> scene_;
  State<D> state_;
  CriticalStep critical_;
  int threads_ = 1;
  std::vector<ThreadSink> sinks_;       // one per thread when threads_ > 1
  std::vector<StepPartial> partial_;    // one per thread, reused every step
  std::vector<Vec<D>> load_before_;     // each load's acceleration at the step's start
  std::vector<ContactCoef> laws_;       // materials x materials
  std::vector<ContactCoef> wall_laws_;  // per planar wall x materials
  HugeVector<PoreSpring<D>> springs_;
  std::vector<BreakEvent> breaks_;
  NeighborList<D> neighbors_;
  std::vector<std::vector<ContactHistory<D>>> wall_history_;  // per planar wall, per element
  // Per planar wall, the mobile elements within r + skin of it at the last neighbour-list
  // build: until the next build nothing else can reach it.
  std::vector<std::vector<int>> wall_near_;
  std::vector<std::vector<int>> load_members_;
  std::vector<int> mobile_;  // indices of the elements that move
  bool all_mobile_ = false;  // no wall elements: mobile_[q] == q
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
  // Some pore-spring set turns element-springs off for its bonded pairs; a bond of such a
  // set broke in the last force evaluation, so the list must admit the pair.
  bool bonds_without_contacts_ = false;
  std::vector<std::uint8_t> lean_sets_;  // per set: undamped, no bending criterion
  // Per set, the short kernel's coefficients (beta with its margin).
  std::vector<law::BondCoef<double>> bond_coefs_;
  // The bond loop that makes the next step's first pass (compute_forces) takes the
  // elements kOpenBlock at a time: a block's sums, centres and rotations (about 300 kB)
  // stay in the core's cache from its springs to its pass. spring_blocks_[b] is the first
  // spring of element block b (b = 0 .. blocks, the last one past the end); empty
  // without springs, or unless every spring has i < j.
  static constexpr std::size_t kOpenBlock = 4096;
  std::vector<std::size_t> spring_blocks_;
  bool opened_ = false;        // the step's first pass was made in the last step's bond loop
  bool simd_ = false;          // the vector loops (simd_kernels.hpp), where the processor has them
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
