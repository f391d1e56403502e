// The energy guard of a run (paper eqs. 1-4 booked as a ledger, model/energy.hpp): the
// balance error against the run's energy budget, and the stops for a run gone unstable.
// Dissipation is booked per mechanism, never inferred from the balance, so the balance
// is a real check: energy created (> 0) or lost without a mechanism booking it (< 0) is a
// failed run, not a result.
#pragma once

#include <array>
#include <cstdint>

#include "core/checkpoint.hpp"
#include "model/energy.hpp"

namespace edem {

class StabilityGuard {
 public:
  // The run's start: its ledger, and the energy scale below which energies are
  // round-off (1e-12 of it) or too small to normalise by (1e-6): the kinetic energy of
  // every mobile element moving one mean radius per critical step.
  void start(const EnergyLedger& e, double energy_scale);
  // The balance residual relative to the run's energy budget so far.
  double balance_error(const EnergyLedger& e) const;
  // Throws StabilityError for a non-finite state, a balance error beyond `energy_growth`
  // of the budget, or (at `sample` steps, which also sample the budget) an error that
  // keeps doubling. `time` and `step` go into the message.
  void check(const EnergyLedger& e, double energy_growth, bool sample, double time,
             std::int64_t step);

  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in);

 private:
  double budget_now(const EnergyLedger& e) const;
  void check_growth(const EnergyLedger& e, double error, double budget, double time,
                    std::int64_t step);

  double initial_balance_ = 0;
  // Largest energy scale at check steps: initial + work + released + dissipated.
  double budget_ = 0;
  double initial_gravitational_ = 0;
  double initial_stored_ = 0;
  double energy_scale_ = 0;
  // The growth test of check_growth(): the balance error's running maximum at the last
  // doubling, where (time, error) the count started, doublings so far, and checks
  // since the last one.
  static constexpr int kGrowthDoublings = 8;
  static constexpr int kGrowthPatience = 20;
  double growth_level_ = 0;
  std::array<double, 2> growth_start_{};
  int growth_doublings_ = 0;
  int growth_checks_ = 0;
};

}  // namespace edem
