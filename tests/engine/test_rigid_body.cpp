// A CDE (elements bonded by pore-springs) moves as one rigid body: pushed and spun in
// zero gravity it keeps its shape, and linear and angular momentum are conserved.
#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "support.hpp"

namespace edem {
namespace {

// Rigid-body initial motion of every element: v = V + Omega x (x - x_cm), omega = Omega.
void push_and_spin(Scene<2>& scene, const Eigen::Vector2d& V, double Omega) {
  Eigen::Vector2d cm = Eigen::Vector2d::Zero();
  for (const auto& e : scene.elements) cm += e.x / static_cast<double>(scene.elements.size());
  for (auto& e : scene.elements) {
    e.v = V + cross(Omega, Eigen::Vector2d(e.x - cm));
    e.omega = Omega;
  }
}

// Largest relative change of any pairwise distance: 0 for a rigid motion.
double worst_shape_change(std::span<const Eigen::Vector2d> x0, std::span<const Eigen::Vector2d> x) {
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      worst = std::max(worst, std::abs((x[i] - x[j]).norm() / (x0[i] - x0[j]).norm() - 1));
  return worst;
}

TEST(RigidBody, SpunAndPushedCdeKeepsShapeAndConservesMomentum) {
  auto scene = test::scene_from(R"(
time: {dt: 5.0e-5, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, eta_en: 0, eta_es: 0, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 3, ny: 2, r: 0.5, pattern: hexagonal, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
)");
  Eigen::Vector2d cm = Eigen::Vector2d::Zero();
  for (const auto& e : scene.elements) cm += e.x / static_cast<double>(scene.elements.size());
  const Eigen::Vector2d V(1.5, -0.4);
  const double Omega = 2.0;
  push_and_spin(scene, V, Omega);
  Simulation<2> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), 9u);  // 4 along the rows, 5 across
  const auto m0 = test::momentum(sim.state());
  const auto x0 = sim.state().x;

  while (sim.steps() < 20000) sim.step();  // 1 s: almost a third of a turn

  const auto m1 = test::momentum(sim.state());
  EXPECT_LT((m1.p - m0.p).norm() / m0.p.norm(), 1e-9);
  EXPECT_LT(std::abs(m1.l - m0.l) / std::abs(m0.l), 1e-9);
  // Shape: every pairwise distance within 1 % of the initial one (centrifugal stretch
  // of the springs is ~ m Omega^2 R / k ~ 1e-3 here).
  const auto& x = sim.state().x;
  EXPECT_LT(worst_shape_change(x0, x), 0.01);
  // One body: every element has turned with the cluster, by Omega * t.
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(sim.state().rotation[i], Omega * sim.time(), 0.01 * Omega * sim.time());
  // and the centre of mass moved in a straight line at V.
  Eigen::Vector2d cm1 = Eigen::Vector2d::Zero();
  for (const auto& xi : x) cm1 += xi / static_cast<double>(x.size());
  EXPECT_LT((cm1 - (cm + V * sim.time())).norm(), 1e-9);
  EXPECT_TRUE(sim.breaks().empty());
}

// Without pore-springs the same elements are a loose set: after the same push and spin
// they do not stay together, so the test above is not passing by accident.
TEST(RigidBody, WithoutPoreSpringsTheElementsFlyApart) {
  auto scene = test::scene_from(R"(
time: {dt: 5.0e-5, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 3, ny: 2, r: 0.5, pattern: hexagonal, material: m, cde: true}
)");
  push_and_spin(scene, {1.5, -0.4}, 2.0);
  Simulation<2> sim(scene);
  const auto x0 = sim.state().x;
  while (sim.steps() < 20000) sim.step();
  EXPECT_GT(worst_shape_change(x0, sim.state().x), 0.2);
}

}  // namespace
}  // namespace edem
