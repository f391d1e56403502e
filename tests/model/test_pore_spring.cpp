// Pore-springs against exact answers: fracture at the critical ratio beta and at the
// Coulomb limit C + mu F_n, in the predicted step and not before.
#include <gtest/gtest.h>

#include <cmath>

#include "model/laws/bond/pore_spring.hpp"
#include "support.hpp"

namespace edem {
namespace {

PairFrame<2> frame_at(double d, Eigen::Vector2d vt = Eigen::Vector2d::Zero()) {
  return {{1, 0}, d, 0.5 * d, 0.5 * d, 0.0, vt};
}

// A spring made between two equal elements one metre apart along x.
PoreSpring<2> made_at_unit_distance() {
  PoreSpring<2> s;
  s.d0 = 1.0;
  s.li0 = 0.5;
  s.n_ref = {1, 0};
  return s;
}

TEST(PoreSpring, HoldsAtBetaAndBreaksJustPastIt) {
  PoreSpringSet set{"s", 1e5, 5e4, 0, 0, 1.5, 1e9, 0.5};
  auto at = made_at_unit_distance();
  SpringTally tally;
  auto out = pore_spring_force<2>(set, at, frame_at(1.5), 0.0, 0.0, 0.0, 0.0, 0.5, 1e-4, tally);
  EXPECT_FALSE(out.broke);
  EXPECT_TRUE(at.intact);
  EXPECT_NEAR(out.force_on_i.x(), 1e5 * 0.5, 1e-6);  // tension pulls i towards j

  auto past = made_at_unit_distance();
  out = pore_spring_force<2>(set, past, frame_at(1.5 * (1 + 1e-12)), 0.0, 0.0, 0.0, 0.0, 0.5, 1e-4,
                             tally);
  ASSERT_TRUE(out.broke);
  EXPECT_EQ(out.broke->mode, BreakMode::Tension);
  EXPECT_FALSE(past.intact);
  EXPECT_EQ(out.force_on_i.norm(), 0.0);  // a broken spring carries nothing
}

TEST(PoreSpring, BreaksInShearInTheStepItPassesTheCoulombLimit) {
  // Compressed by 1 mm: F_n = 100 N, limit = C + mu F_n = 50 + 0.5 * 100 = 100 N.
  PoreSpringSet set{"s", 1e5, 1e5, 0, 0, 1.5, 50, 0.5};
  auto p = made_at_unit_distance();
  // Element i turns by -w dt each step with the line of centres fixed: the common
  // point's tangential displacement is u = li0 w t, the force k_ps u d0 / d.
  const double dt = 1e-3, w = 0.0246, d = 0.999;
  const double per_step = 1e5 * 0.5 * w * dt / d;  // 1.2312... N a step
  const int expected = static_cast<int>(std::floor(100 / per_step)) + 1;
  int broke_at = -1;
  for (int n = 1; n <= 200 && broke_at < 0; ++n) {
    SpringTally tally;
    const auto out =
        pore_spring_force<2>(set, p, frame_at(d), -w * dt * n, 0.0, 0.0, 0.0, 0.5, dt, tally);
    if (out.broke) {
      broke_at = n;
      EXPECT_EQ(out.broke->mode, BreakMode::Shear);
      EXPECT_NEAR(out.broke->fn, 100.0, 1e-9);
      EXPECT_GT(out.broke->fs, 100.0);
    } else {
      EXPECT_NEAR(out.force_on_i.y(), per_step * n, 1e-9);
      EXPECT_NEAR(out.moment_i, 1e5 * 0.5 * w * dt * n * 0.5, 1e-9);  // k u li0
    }
  }
  EXPECT_EQ(broke_at, expected);
}

TEST(PoreSpring, TensionLowersTheShearStrength) {
  // Stretched by 1 mm: F_n = -100 N, limit = 150 - 0.5 * 100 = 100 N.
  PoreSpringSet set{"s", 1e5, 1e5, 0, 0, 1.5, 150, 0.5};
  auto p = made_at_unit_distance();
  SpringTally tally;
  // Turn element i so that the tangential force k u d0 / d is 99.9 N, then 100.1 N.
  auto turn_for = [](double force) { return -force * 1.001 / (1e5 * 0.5); };
  EXPECT_FALSE(
      pore_spring_force<2>(set, p, frame_at(1.001), turn_for(99.9), 0.0, 0.0, 0.0, 0.5, 1e-3, tally)
          .broke);
  EXPECT_TRUE(pore_spring_force<2>(set, p, frame_at(1.001), turn_for(100.1), 0.0, 0.0, 0.0, 0.5,
                                   1e-3, tally)
                  .broke);
}

// A bonded pair flying apart in a full simulation: the spring breaks in the first step
// whose centre-distance ratio exceeds beta, and the break log says so.
TEST(PoreSpring, PairPulledApartBreaksAtTheFirstStepPastBeta) {
  const auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5}
pore_spring_sets:
  bond: {k_pn: 1.0e2, k_ps: 5.0e1, beta: 1.2, cohesion: 1.0e6}
elements:
  - {id: 10, x: [0, 0], r: 0.5, material: m, v: [-0.5, 0]}
  - {id: 20, x: [1, 0], r: 0.5, material: m, v: [0.5, 0]}
pore_springs:
  - {list: [[10, 20]], set: bond}
)");
  Simulation<2> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), 1u);
  double previous_ratio = 1.0;
  while (sim.breaks().empty() && sim.time() < 1.0) {
    previous_ratio = (sim.state().x[1] - sim.state().x[0]).norm();
    sim.step();
  }
  ASSERT_EQ(sim.breaks().size(), 1u);
  const auto& e = sim.breaks()[0];
  const double ratio = (sim.state().x[1] - sim.state().x[0]).norm();
  EXPECT_EQ(e.mode, BreakMode::Tension);
  EXPECT_LE(previous_ratio, 1.2);
  EXPECT_GT(ratio, 1.2);
  EXPECT_DOUBLE_EQ(e.ratio, ratio);
  EXPECT_EQ(e.step, sim.steps());
  EXPECT_FALSE(sim.pore_springs()[0].intact);
}

TEST(PoreSpring, RulesBondInsideAndBetweenCdesWithTheirOwnSets) {
  const auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 0.1}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5}
pore_spring_sets:
  inside: {k_pn: 1.0e5, beta: 1.5, cohesion: 1.0e6}
  between: {k_pn: 1.0e3, beta: 1.005, cohesion: 1.0e4}
generators:
  - lattice: {origin: [0, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
  - lattice: {origin: [2, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
)");
  Simulation<2> sim(scene);
  int inside = 0, between = 0;
  for (const auto& p : sim.pore_springs()) (p.set == 0 ? inside : between)++;
  EXPECT_EQ(inside, 8);   // 4 touching pairs in each 2 x 2 square
  EXPECT_EQ(between, 2);  // the two facing columns touch in two places
}

}  // namespace
}  // namespace edem
