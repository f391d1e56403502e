// No secular energy drift: an undamped bonded lattice keeps its total energy, and a
// damped impact's energy balance (stored + dissipated = initial) closes.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace edem {
namespace {

// test::kBondedLattice with every element given a different velocity and spin: the
// lattice vibrates in all modes.
Simulation<2> vibrating_lattice(double dt_fraction) {
  auto scene = test::scene_from(test::kBondedLattice);
  scene.dt = dt_fraction * critical_time_step(scene).dt;
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = 0.7 * static_cast<double>(k);
    scene.elements[k].v = 0.05 * Eigen::Vector2d(std::sin(a), std::cos(1.3 * a));
    scene.elements[k].omega = 0.05 * std::sin(2.1 * a);
  }
  return Simulation<2>(scene);
}

TEST(Energy, UndampedBondedLatticeHasNoSecularDrift) {
  // dt = critical / 100, 1e5 steps.
  auto sim = vibrating_lattice(0.01);
  ASSERT_EQ(sim.pore_springs().size(), 40u);
  const double e0 = sim.energy().mechanical() - sim.energy().gravitational;
  ASSERT_GT(e0, 0);
  double worst = 0;
  while (sim.steps() < 100000) {
    sim.step();
    ASSERT_EQ(sim.energy().dissipated, 0.0);
    worst = std::max(worst, std::abs(sim.energy().mechanical() - e0) / e0);
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(sim.energy().elastic_pore, 0);  // the springs were really working
}

TEST(Energy, DampedImpactBalancesStoredAndDissipatedEnergy) {
  Simulation<2> sim(test::scene_from(R"(
time: {dt: 1.0e-5, end: 0.2}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, eta_en: 1.0e3, eta_es: 5.0e2, mu: 0.3}
elements:
  - {id: 0, x: [-0.55, 0], r: 0.5, material: m, v: [1, 0], omega: 3}
  - {id: 1, x: [0.55, 0.2], r: 0.5, material: m, v: [-1, 0]}
)"));
  const double e0 = sim.energy().mechanical();
  while (sim.steps() < 20000) sim.step();
  const auto& e = sim.energy();
  EXPECT_GT(e.dissipated, 0.1 * e0);
  EXPECT_NEAR(e.mechanical() + e.dissipated, e0, 1e-3 * e0);
  EXPECT_LT(sim.balance_error(), 1e-3);
}

}  // namespace
}  // namespace edem
