#include "engine/stability_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace edem {

void StabilityGuard::start(const EnergyLedger& e, double energy_scale) {
  initial_gravitational_ = e.gravitational;
  initial_stored_ =
      e.kinetic_translational + e.kinetic_rotational + e.elastic_element + e.elastic_pore;
  initial_balance_ = e.balance();
  budget_ = initial_stored_;
  energy_scale_ = energy_scale;
}

// The run's energy scale: what it started with, the loads' work, the gravity released
// and what was dissipated; the largest value sampled at check steps, and now.
double StabilityGuard::budget_now(const EnergyLedger& e) const {
  return std::max(budget_, initial_stored_ + std::abs(e.external_work) +
                               std::abs(e.gravitational - initial_gravitational_) + e.dissipated);
}

double StabilityGuard::balance_error(const EnergyLedger& e) const {
  const double residual = e.balance() - initial_balance_;
  const double reference = std::max(budget_now(e), 1e-6 * energy_scale_);
  return reference > 0 ? std::abs(residual) / reference : 0.0;
}

void StabilityGuard::check(const EnergyLedger& e, double energy_growth, bool sample, double time,
                           std::int64_t step) {
  const double stored = e.kinetic_translational + e.kinetic_rotational;
  if (!std::isfinite(stored) || !std::isfinite(e.elastic_element) ||
      !std::isfinite(e.elastic_pore)) {
    std::ostringstream msg;
    msg << "unstable: non-finite state at t = " << time << " s (step " << step
        << "); reduce time.dt";
    throw StabilityError(msg.str());
  }
  const double budget = budget_now(e);
  if (sample) budget_ = budget;
  const double residual = e.balance() - initial_balance_;
  const double error = balance_error(e);
  if (error > energy_growth && std::abs(residual) > 1e-12 * energy_scale_) {
    std::ostringstream msg;
    msg << "unstable: energy " << (residual > 0 ? "grew" : "vanished") << " by "
        << std::abs(residual) << " J, " << error << " of the run's energy budget (" << budget
        << " J), more than stability.energy_growth = " << energy_growth << ", at t = " << time
        << " s (step " << step << "); reduce time.dt";
    throw StabilityError(msg.str());
  }
  if (sample) check_growth(e, error, budget, time, step);
}

// A growing oscillation, caught long before it is a fraction energy_growth of the budget:
// a large budget (a body dropped from high up, say) can hide a residual that grows for
// thousands of steps before it gets there. The balance error's running maximum is
// followed at check steps: an explicit scheme past its stability limit makes it grow
// geometrically, doubling at check after check, whereas an accurate run's error jumps
// at events (an impact, a break) and then stays, relative to a budget that grows with
// the motion. kGrowthDoublings doublings, each within kGrowthPatience checks of the
// last, above a floor well clear of round-off (1e-7 of the budget, and 1e-10 of the
// energy scale), stop it.
void StabilityGuard::check_growth(const EnergyLedger& e, double error, double budget, double time,
                                  std::int64_t step) {
  if (error <= 1e-7 || std::abs(e.balance() - initial_balance_) <= 1e-10 * energy_scale_) return;
  const double residual = error;
  if (growth_level_ > 0 && residual >= 2 * growth_level_) {
    growth_level_ = residual;
    growth_checks_ = 0;
    if (++growth_doublings_ < kGrowthDoublings) return;
  } else {
    // A first level, or the last doubling is too long ago: count afresh from the
    // running maximum.
    if (growth_level_ > 0 && ++growth_checks_ <= kGrowthPatience) return;
    growth_level_ = std::max(growth_level_, residual);
    growth_start_ = {time, growth_level_};
    growth_doublings_ = 0;
    growth_checks_ = 0;
    return;
  }
  std::ostringstream msg;
  msg << "unstable: the energy balance error doubled " << growth_doublings_
      << " times in a row, from " << growth_start_[1] << " at t = " << growth_start_[0] << " s to "
      << residual << " of the budget (" << budget << " J) at t = " << time << " s (step " << step
      << "): an oscillation is growing; reduce time.dt";
  throw StabilityError(msg.str());
}

void StabilityGuard::save(CheckpointWriter& out) const {
  out.pod(initial_balance_);
  out.pod(budget_);
  out.pod(initial_gravitational_);
  out.pod(initial_stored_);
  out.pod(energy_scale_);
  out.pod(growth_level_);
  out.pod(growth_start_);
  out.pod(growth_doublings_);
  out.pod(growth_checks_);
}

void StabilityGuard::restore(CheckpointReader& in) {
  in.pod(initial_balance_);
  in.pod(budget_);
  in.pod(initial_gravitational_);
  in.pod(initial_stored_);
  in.pod(energy_scale_);
  in.pod(growth_level_);
  in.pod(growth_start_);
  in.pod(growth_doublings_);
  in.pod(growth_checks_);
}

}  // namespace edem
