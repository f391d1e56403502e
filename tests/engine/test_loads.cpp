// Loads of eq. (3) and damping of eqs. (1), (2) against exact answers.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace edem {
namespace {

const char* kFree = R"(
time: {dt: 1.0e-3, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m, group: pushed}
  - {id: 1, x: [5, 0], r: 0.5, material: m, v: [2, 0], omega: 4}
)";

TEST(Loads, PulseDeliversItsImpulseAndItsWork) {
  // 10 G for 0.05 s on element 0: dv = 98.1 * 0.05 = 4.905 m/s, work = m dv^2 / 2.
  Simulation<2> sim(test::scene_from(std::string(kFree) + R"(
loads:
  - {group: pushed, acceleration: [98.1, 0], from: 0.1, until: 0.15}
)"));
  while (sim.steps() < 500) sim.step();
  const double m = sim.state().mass[0];
  EXPECT_NEAR(sim.state().v[0].x(), 4.905, 1e-9);
  EXPECT_EQ(sim.state().v[1].x(), 2.0);  // the load is on its group only
  EXPECT_NEAR(sim.energy().external_work, 0.5 * m * 4.905 * 4.905, 1e-9 * m);
  EXPECT_LT(sim.balance_error(), 1e-12);
}

TEST(Loads, GravityOnASlopeIsExactFreeFall) {
  Simulation<2> sim(
      test::scene_from(std::string(kFree) + "gravity: {magnitude: 9.81, slope_deg: 30}\n"));
  while (sim.steps() < 1000) sim.step();
  // Leapfrog is exact for a constant force: x = g t^2 / 2.
  const Eigen::Vector2d g(9.81 * 0.5, -9.81 * std::sqrt(3.0) / 2);
  EXPECT_LT((sim.state().x[0] - 0.5 * g).norm(), 1e-12);
  EXPECT_LT(sim.balance_error(), 1e-12);
}

TEST(Loads, MassProportionalDampingDecaysExponentially) {
  // C/m = D/I = 2 /s: v = v0 exp(-2 t), omega likewise; exact for a free element.
  Simulation<2> sim(test::scene_from(
      std::string(kFree) + "damping: {translational: 2, rotational: 2}\n", {"time.dt=1.0e-4"}));
  while (sim.steps() < 10000) sim.step();
  EXPECT_NEAR(sim.state().v[1].x(), 2 * std::exp(-2.0), 1e-12);
  EXPECT_NEAR(sim.state().omega[1], 4 * std::exp(-2.0), 1e-12);
  // All the lost kinetic energy is booked as dissipated.
  EXPECT_LT(sim.balance_error(), 1e-12);
}

TEST(PlanarWall, SegmentAndPlaneHoldTheSameRestingDisk) {
  // A disk at rest on a plane and on a segment under it settles to m g / k_en overlap.
  for (const char* wall : {"{type: plane, point: [0, 0], normal: [0, 1], material: m}",
                           "{type: segment, from: [-2, 0], to: [2, 0], material: m}"}) {
    Simulation<2> sim(test::scene_from(std::string(R"(
time: {dt: 1.0e-4, end: 1.0}
gravity: {vector: [0, -9.81]}
materials:
  m: {rho: 100, k_en: 3.0e5, eta_en: 2.0e3}
elements:
  - {id: 0, x: [0, 0.5], r: 0.5, material: m}
planar_walls:
  - )") + wall + "\n"));
    while (sim.steps() < 10000) sim.step();
    const double m = sim.state().mass[0];
    EXPECT_NEAR(0.5 - sim.state().x[0].y(), m * 9.81 / 3.0e5, 1e-6) << wall;
  }
}

}  // namespace
}  // namespace edem
