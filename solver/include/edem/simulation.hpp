// The step loop of Fig. 6, the only place that knows the order: detect contacts ->
// element-spring forces -> pore-spring forces and fracture checks -> sum forces and
// moments with gravity, loads and damping -> integrate.
#pragma once

#include <cstdint>
#include <vector>

#include "edem/element_spring.hpp"
#include "edem/energy.hpp"
#include "edem/neighbor_grid.hpp"
#include "edem/pore_spring.hpp"
#include "edem/scene.hpp"
#include "edem/state.hpp"

namespace edem {

template <int D>
class Simulation {
 public:
  explicit Simulation(Scene<D> scene);

  // One explicit step of size scene().dt. Throws StabilityError when the state turns
  // non-finite or energy appears from nowhere.
  void step();

  const Scene<D>& scene() const { return scene_; }
  const State<D>& state() const { return state_; }
  State<D>& state() { return state_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const EnergyLedger& energy() const { return energy_; }
  // Energy balance residual relative to the energy budget of the run so far.
  double balance_error() const;
  const std::vector<PoreSpring<D>>& pore_springs() const { return springs_; }
  const std::vector<BreakEvent>& breaks() const { return breaks_; }
  const NeighborList<D>& neighbors() const { return neighbors_; }
  double skin() const { return skin_; }
  double max_speed() const;

 private:
  void compute_forces();
  void apply_pair(int i, int j, const PairFrame<D>& f, const Vec<D>& force_on_i);
  void apply_dashpot(int i, int j, const PairFrame<D>& f, const Vec<D>& on_i);
  double load_weight(const Load<D>& load) const;
  void book_dashpot_work(int i, const Vec<D>& v_before, const Spin<D>& w_before);
  void update_energy_totals();
  void check_stability();
  [[noreturn]] void stop_deep_overlap(int i, int j, double overlap) const;

  Scene<D> scene_;
  State<D> state_;
  std::vector<ContactLaw> laws_;       // materials x materials
  std::vector<ContactLaw> wall_laws_;  // per planar wall x materials
  std::vector<PoreSpring<D>> springs_;
  std::vector<BreakEvent> breaks_;
  NeighborList<D> neighbors_;
  std::vector<std::vector<Vec<D>>> wall_history_;  // per planar wall, per element
  std::vector<std::vector<int>> load_members_;
  std::vector<int> mobile_;  // indices of the elements that move
  // The dashpots' share of each element's force and moment, kept only in scenes with
  // dashpots: their work is booked exactly in the kicks (see step()).
  bool dashpots_ = false;
  std::vector<Vec<D>> dashpot_force_;
  std::vector<Spin<D>> dashpot_moment_;
  double skin_ = 0;
  double max_disp2_ = 0;  // since the last neighbour-list build
  double r_min_ = 0;      // smallest element radius: the tunnelling and overlap scale

  double time_ = 0;
  std::int64_t steps_ = 0;
  EnergyLedger energy_;
  SpringTally tally_;
  double initial_balance_ = 0;
  double budget_ = 0;  // largest energy scale seen: initial + work + released + dissipated
  double initial_gravitational_ = 0;
  double initial_stored_ = 0;
  // Kinetic energy of every element moving one mean radius per critical step: the scale
  // below which energies are round-off (1e-12 of it) or too small to normalise by (1e-6).
  double energy_scale_ = 0;
};

}  // namespace edem
