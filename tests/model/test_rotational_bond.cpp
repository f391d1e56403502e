// The pore-spring's rotational part against exact answers: a rigid motion loads nothing,
// the counter-rotation mode of a bonded square rings at sqrt(4 k_pr / I), a bonded
// cantilever matches the discrete beam, a block stands below its tipping angle and topples
// above it, a pure pull breaks at the smaller of beta and the Coulomb apex, CDEs have no
// floppy modes, and the assembled critical step bounds the exact one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "analysis/bodies.hpp"
#include "analysis/metrics.hpp"
#include "model/critical_step.hpp"
#include "model/setup.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace edem {
namespace {

// Four elements r = 0.5 touching in a square, bonded along the edges only (no diagonal).
const char* kSquare = R"(
time: {dt: 1.0e-4, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
)";

TEST(RotationalBond, RigidTurnAndShiftLoadNothing) {
  // An irregular CDE of several radii (Fig. 4's kind), turned by 2.5 rad about a far point
  // and shifted: every pore-spring's force and moment is zero to round-off.
  auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 1.0}
materials:
  m: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
generators:
  - polygon: {vertices: [[0, 0], [3, 0], [3.5, 2], [1, 2.5]], radii: [0.5, 0.3, 0.15], material: m}
pore_springs:
  - {pairs: same_cde, gap: 0.05, set: inside}
)");
  Simulation<2> sim(scene);
  ASSERT_GT(sim.pore_springs().size(), 10u);
  auto& s = sim.state();
  const double a = 2.5;
  const Eigen::Rotation2Dd turn(a);
  const Eigen::Vector2d about(7, -3), shift(0.3, 1.1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] = about + turn * (s.x[i] - about) + shift;
    s.rotation[i] += a;
  }
  const PoreSpringSet& set = scene.pore_spring_sets[0];
  double largest_force = 0, largest_moment = 0;
  for (auto p : sim.pore_springs()) {
    // The spring's line has turned by a in one jump (< pi): its unwrapped turn follows.
    const auto f = pair_frame<2>(s.x[p.i], s.x[p.j], s.v[p.i], s.v[p.j], 0.0, 0.0, s.radius[p.i],
                                 s.radius[p.j]);
    SpringTally tally;
    const auto out = pore_spring_force<2>(set, p, f, s.rotation[p.i], s.rotation[p.j], 0.0, 0.0,
                                          0.5, 1e-4, tally);
    ASSERT_FALSE(out.broke);
    EXPECT_NEAR(bond_turn(p, f.n), a, 1e-12);
    largest_force = std::max(largest_force, out.force_on_i.norm());
    largest_moment = std::max({largest_moment, std::abs(out.moment_i), std::abs(out.moment_j)});
    EXPECT_LT(tally.elastic_pore, 1e-12);
  }
  // Against the scale of the springs: k_pn x r_min = 6.75e6 N.
  EXPECT_LT(largest_force, 1e-6);
  EXPECT_LT(largest_moment, 1e-6);
}

TEST(RotationalBond, CounterRotationModeRingsAtItsFrequency) {
  // Spins +w, -w, -w, +w (neighbours opposite, like meshing gears): the common points
  // move together, so the normal and tangential springs stay unloaded and only the
  // rotational springs act, two per element: I theta'' = -2 k_pr (2 theta), omega =
  // sqrt(4 k_pr / I), k_pr = k_pn r^2 / 3. The centres never move.
  auto period_of = [](const std::vector<std::string>& set) {
    auto scene = test::scene_from(kSquare, set);
    const double w0 = 0.01;
    const double spin[] = {w0, -w0, -w0, w0};  // lattice order: (0,0), (1,0), (0,1), (1,1)
    for (std::size_t k = 0; k < 4; ++k) scene.elements[k].omega = spin[k];
    Simulation<2> sim(scene);
    const auto x0 = sim.state().x;
    double first = -1, previous = sim.state().omega[0], moved = 0;
    int crossings = 0;
    while (sim.time() < 1.0 && crossings < 5) {
      sim.step();
      const double w = sim.state().omega[0];
      if ((previous > 0) != (w > 0)) {
        // Linear interpolation of the zero crossing inside the step.
        const double t = sim.time() - sim.scene().dt * w / (w - previous);
        if (crossings == 0) first = t;
        if (++crossings == 5) return std::pair{(t - first) / 2, moved};
      }
      previous = w;
      for (std::size_t k = 0; k < 4; ++k)
        moved = std::max(moved, (sim.state().x[k] - x0[k]).norm());
    }
    return std::pair{-1.0, moved};
  };
  const double r = 0.5, m = 100 * std::numbers::pi * r * r, I = 0.5 * m * r * r;
  const double k_pr = 3.0e5 * r * r / 3;
  const double expected = 2 * std::numbers::pi / std::sqrt(4 * k_pr / I);  // 0.0623 s
  const auto [period, moved] = period_of({});
  EXPECT_NEAR(period / expected, 1.0, 1e-4) << "period " << period << " s";
  EXPECT_LT(moved, 1e-12);
  // Half the stiffness, sqrt(2) the period.
  const auto [slower, _] = period_of({"pore_spring_sets.inside.k_pr=" + std::to_string(k_pr / 2)});
  EXPECT_NEAR(slower / expected, std::sqrt(2.0), 1e-4);
  // Without the rotational part (the two-spring bond) the mode is floppy: no restoring
  // moment, the spins never reverse.
  const auto [never, __] = period_of({"pore_spring_sets.inside.k_pr=0"});
  EXPECT_EQ(never, -1.0);
  std::printf("[ measured ] counter-rotation period %.6g s, predicted %.6g s\n", period, expected);
}

// A chain of n + 1 elements along x, element 0 a wall element (clamped: it neither moves
// nor turns), a transverse tip load P on the last one, damped to rest. Each bond carries
// the shear P through its tangential spring, k_ps u = P with u = (y_k - y_{k-1}) -
// (d/2)(theta_{k-1} + theta_k), and the bending moment at its common point through its
// rotational spring, k_pr (theta_k - theta_{k-1}) = P d (n - k + 1/2). So
//   theta_n = P d n^2 / (2 k_pr),  y_n = n P / k_ps + (d/2) sum_k (theta_{k-1} + theta_k).
TEST(RotationalBond, CantileverMatchesTheDiscreteBeam) {
  const int n = 10;
  const double d = 1.01, P = 1.0, r = 0.5;
  const double k_pn = 3.0e5, k_ps = 1.5e5;
  char yaml[2048];
  std::snprintf(yaml, sizeof yaml, R"(
time: {dt: 2.0e-3, end: 40.0}
damping: {translational: 1.2, rotational: 1.2}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 0, mu: 0}
pore_spring_sets:
  bond: {k_pn: %g, k_ps: %g, beta: 1.5, cohesion: 1.0e9, mu: 1.0}
elements:
  - {id: 0, x: [0, 0], r: %g, material: m, wall: true}
generators:
  - lattice: {origin: [%g, 0], nx: %d, ny: 1, r: %g, spacing: %g, material: m, first_id: 1}
  - lattice: {origin: [%g, 0], nx: 1, ny: 1, r: %g, material: m, group: tip, first_id: %d}
pore_springs:
  - {pairs: any, gap: 0.02, set: bond}
loads:
  - {group: tip, acceleration: [0, %.17g]}
)",
                k_pn, k_ps, r, d, n - 1, r, d, n * d, r, n, P / (100 * std::numbers::pi * r * r));
  Simulation<2> sim(test::scene_from(yaml));
  ASSERT_EQ(sim.pore_springs().size(), static_cast<std::size_t>(n));
  sim.advance(20000);
  const auto& s = sim.state();
  const auto beam = test::discrete_beam(n, d, P, k_pn * r * r / 3, k_ps);
  const auto& theta = beam.theta;
  const double y = beam.y[n];
  ASSERT_EQ(s.id[n], n);
  EXPECT_NEAR(s.rotation[n] / theta[n], 1.0, 1e-3) << s.rotation[n];
  EXPECT_NEAR(s.x[n].y() / y, 1.0, 1e-3) << s.x[n].y();
  EXPECT_LT(sim.max_speed(), 1e-7);  // at rest
  // Every element's turn and deflection, not only the tip's.
  for (int k = 1; k <= n; ++k) {
    EXPECT_NEAR(s.rotation[k], theta[k], 1e-3 * theta[n]) << "element " << k;
    EXPECT_NEAR(s.x[k].y(), beam.y[k], 1e-3 * y) << "element " << k;
  }
  std::printf("[ measured ] cantilever tip: turn %.6g (beam %.6g), deflection %.6g m (beam %.6g)\n",
              s.rotation[n], theta[n], s.x[n].y(), y);
}

// A square-packed block of nx x ny elements (Table 3, r = 0.5), one CDE, resting on a
// level planar floor with gravity tilted by the slope. Contacts touch under the bottom
// centres, so it tips when tan(slope) > (nx - 1) r / (ny r); with mu = 1 it does not slide
// below 45 degrees. Gravity comes on at once, and Table 3's dashpots (zeta = 0.004) would
// let the block rock for seconds: global damping (3/s) brings it to its static state. It
// does not stop a mechanism: a floppy block creeps at the terminal speed g sin(a) / 3.
struct BlockRun {
  double drift = 0;     // centre-of-mass travel over the run, m
  double creep = 0;     // ... over its last quarter, after it has settled, m
  double rotation = 0;  // rigid-fit turn at the end, rad
};
BlockRun block_on_slope(int nx, int ny, double slope_deg, double end, const char* k_pr) {
  char yaml[2048];
  std::snprintf(yaml, sizeof yaml, R"(
time: {dt: 1.0e-4, end: %g}
gravity: {magnitude: 9.81, slope_deg: %g}
damping: {translational: 3, rotational: 3}
materials:
  t3: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 1.2e7, k_ps: 3.0e6, k_pr: %s, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0.5], nx: %d, ny: %d, r: 0.5, material: t3, cde: true}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: t3}
pore_springs:
  - {pairs: same_cde, set: inside}
)",
                end, slope_deg, k_pr, nx, ny);
  Simulation<2> sim(test::scene_from(yaml));
  std::vector<int> all(sim.state().size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  const auto c0 = FractureMetrics<2>::rigid_fit(sim, all).centre;
  const auto steps = std::llround(end / sim.scene().dt);
  sim.advance(steps - steps / 4);
  const auto c_half = FractureMetrics<2>::rigid_fit(sim, all).centre;
  sim.advance(steps / 4);
  const auto fit = FractureMetrics<2>::rigid_fit(sim, all);
  return {(fit.centre - c0).norm(), (fit.centre - c_half).norm(), fit.rotation};
}

TEST(RotationalBond, BlockStandsBelowItsTippingAngleAndTopplesAbove) {
  // The review's case: 3 wide x 2 high on 30 degrees (tipping at 45) stands. The two-spring
  // bond let it creep 0.43 m in 1.5 s on counter-spinning elements.
  // It settles (its weight on the contact springs, and some slip of the lightly loaded
  // upslope contact while it rocks at the start), then rests: no creep over the last second.
  const auto stands = block_on_slope(3, 2, 30, 4.0, "auto");
  EXPECT_LT(stands.drift, 0.05) << stands.drift;
  EXPECT_LT(stands.creep, 1e-5) << stands.creep;
  EXPECT_LT(std::abs(stands.rotation), 1e-2);
  const auto creeps = block_on_slope(3, 2, 30, 4.0, "0");
  EXPECT_GT(creeps.drift, 0.2) << "the floppy block should creep";
  EXPECT_GT(creeps.creep, 0.03);
  // 3 x 3 tips at atan(2/3) = 33.7 degrees: it stands at 30 and topples at 40 (mu = 1 >
  // tan 40: it does not slide; the turn is downslope, negative).
  const auto tall = block_on_slope(3, 3, 30, 6.0, "auto");  // taller: slower to settle
  EXPECT_LT(tall.drift, 0.05) << tall.drift;
  EXPECT_LT(tall.creep, 1e-5) << tall.creep;
  const auto topples = block_on_slope(3, 3, 40, 3.0, "auto");
  EXPECT_LT(topples.rotation, -std::numbers::pi / 4) << topples.rotation;
  std::printf(
      "[ measured ] 3x2 on 30 deg: moves %.3g m, in the last second %.3g m (k_pr 0: %.3g m, "
      "%.3g m); 3x3 on 30 deg: %.3g m, %.3g m in the last 1.5 s; 3x3 on 40 deg: turn %.3g rad in 3 "
      "s\n",
      stands.drift, stands.creep, creeps.drift, creeps.creep, tall.drift, tall.creep,
      topples.rotation);
}

TEST(RotationalBond, PurePullBreaksAtTheSmallerOfBetaAndTheCoulombApex) {
  // Table 4's inside set on r = 0.5: the Coulomb line C + mu F_n closes in tension at
  // F_n = -C / mu, i.e. d / d0 = 1 + C / (mu k_pn d0) = 1.0222 < beta = 1.5: mode `apex`,
  // with no tangential force. A cohesion so large that the apex lies past beta: `tension`.
  auto pull_until_break = [](double cohesion, double beta) {
    PoreSpringSet set{"inside", 4.5e7, 2.25e7, 0, 0, beta, cohesion, 1.0};
    PoreSpring<2> p;
    p.d0 = 1.0;
    p.li0 = 0.5;
    p.n_ref = {1, 0};
    p.k_r = set.rotational_stiffness(0.5, 0.5);
    for (int k = 1; k < 1000000; ++k) {
      const double d = 1.0 + 1e-6 * k;
      SpringTally tally;
      const auto out = pore_spring_force<2>(set, p, {{1, 0}, d, 0.5 * d, 0.5 * d, 1e-6, {0, 0}},
                                            0.0, 0.0, 0.0, 0.0, 0.5, 1.0, tally);
      if (out.broke) return *out.broke;
    }
    return BreakLoad{};
  };
  const auto apex = pull_until_break(1.0e6, 1.5);
  EXPECT_EQ(apex.mode, BreakMode::Apex);
  EXPECT_NEAR(apex.ratio, 1 + 1.0e6 / 4.5e7, 1.01e-6);
  EXPECT_GT(apex.ratio, 1 + 1.0e6 / 4.5e7);
  EXPECT_EQ(apex.fs, 0.0);
  const auto tension = pull_until_break(1.0e9, 1.5);
  EXPECT_EQ(tension.mode, BreakMode::Tension);
  EXPECT_NEAR(tension.ratio, 1.5, 1.01e-6);
  EXPECT_GT(tension.ratio, 1.5);
}

TEST(RotationalBond, BendingAwareBetaBreaksTheExtremeFibre) {
  // Stretch 0 and relative turn delta: the extreme fibre's stretch R |delta| reaches
  // (beta - 1) d0 at delta = 0.1 rad for beta = 1.05, d0 = 1, R = 0.5. Off by default.
  PoreSpringSet set{"s", 1e5, 5e4, 0, 0, 1.05, 1e12, 1.0};
  auto at = [&](double delta) {
    PoreSpring<2> p;
    p.d0 = 1.0;
    p.li0 = 0.5;
    p.n_ref = {1, 0};
    SpringTally tally;
    return pore_spring_force<2>(set, p, {{1, 0}, 1.0, 0.5, 0.5, 0, {0, 0}}, 0.0, delta, 0.0, 0.0,
                                0.5, 1e-4, tally)
        .broke;
  };
  EXPECT_FALSE(at(0.1001));
  set.beta_bending = true;
  EXPECT_FALSE(at(0.0999));
  ASSERT_TRUE(at(0.1001));
  EXPECT_EQ(at(0.1001)->mode, BreakMode::Bending);
}

TEST(RotationalBond, TheRotationalSpringsEnergyIsBookedAndReleased) {
  // The counter-rotating square, undamped: all energy goes between spin and the
  // rotational springs, and the balance closes; a break books what the spring held.
  auto scene = test::scene_from(
      kSquare, {"pore_spring_sets.inside.beta_bending=true", "pore_spring_sets.inside.beta=1.01"});
  const double w0 = 2.0;
  const double spin[] = {w0, -w0, -w0, w0};
  for (std::size_t k = 0; k < 4; ++k) scene.elements[k].omega = spin[k];
  Simulation<2> sim(scene);
  const double e0 = sim.energy().kinetic_rotational;
  double stored = 0;
  while (sim.breaks().empty() && sim.time() < 0.5) {
    sim.step();
    stored = std::max(stored, sim.energy().elastic_pore);
    EXPECT_LT(sim.balance_error(), 1e-3);
  }
  // Amplitude w0 / omega = 0.0198 rad per element (omega = 101 rad/s), delta = 2 theta:
  // R |delta| reaches 0.0198 m > (beta - 1) d0 = 0.01 m, so the bonds break on the way, in
  // bending mode, with the energy they held dissipated.
  ASSERT_FALSE(sim.breaks().empty());
  EXPECT_EQ(sim.breaks()[0].mode, BreakMode::Bending);
  EXPECT_GT(stored, 0.01 * e0);
  EXPECT_GT(sim.energy().dissipated, 0.0);
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_LT(sim.balance_error(), 1e-3);
}

TEST(RotationalBond, ElementSpringsCanBeTurnedOffForBondedPairs) {
  // Two bonded elements pushed together: with element-springs on, the pair's normal
  // stiffness is k_en + k_pn; off, k_pn alone: the compression half-period is pi sqrt(m /
  // (2 k)), so it is sqrt((k_en + k_pn) / k_pn) = 2 times longer off.
  auto half_period = [](const char* contacts) {
    auto scene = test::scene_from(std::string(R"(
time: {dt: 1.0e-5, end: 1.0}
materials:
  m: {rho: 100, k_en: 9.0e5, k_es: 0, mu: 0}
pore_spring_sets:
  bond: {k_pn: 3.0e5, k_ps: 0, beta: 1.5, cohesion: 1.0e9, mu: 1.0, element_springs: )") +
                                  contacts + R"(}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m, v: [0.01, 0]}
  - {id: 1, x: [1, 0], r: 0.5, material: m, v: [-0.01, 0]}
pore_springs:
  - {list: [[0, 1]], set: bond}
)");
    Simulation<2> sim(scene);
    while (sim.time() < 1.0 && sim.state().v[0].x() > 0) sim.step();
    return sim.time();
  };
  const double m = 100 * std::numbers::pi * 0.25;
  const double on = half_period("true"), off = half_period("false");
  // The velocity reverses at a quarter period: pi/2 sqrt(m / (2 k)).
  EXPECT_NEAR(on, 0.5 * std::numbers::pi * std::sqrt(m / (2 * 1.2e6)), 2e-5);
  EXPECT_NEAR(off, 0.5 * std::numbers::pi * std::sqrt(m / (2 * 3.0e5)), 2e-5);
}

// The floppy internal modes of each CDE's own pore-springs at set-up: the two-spring bond
// leaves the review's counts (Fig. 3: 2; Figs. 7-9: 1 per 2x2 block, 5 per hollow ring;
// Fig. 4: 13; Fig. 10: 45 in 19 CDEs); with the rotational part there are none.
TEST(RotationalBond, PaperCdesHaveNoFloppyModes) {
  struct Case {
    const char* scene;
    long without;  // with k_pr = 0 in every set
  } cases[] = {{"fig3_case1.yaml", 2},
               {"fig4_shapes.yaml", 13},
               {"fig8_model1.yaml", 24},
               {"fig9_model2.yaml", 75},
               {"fig10_irregular.yaml", 45}};
  for (const auto& c : cases) {
    auto count = [&](bool zero) {
      auto scene = load_scene(std::string(EDEM_CONFIGS) + "/scenes/" + c.scene);
      if (zero)
        for (auto& p : scene.pore_spring_sets) p.k_pr_auto = false, p.k_pr = 0;
      const auto state = make_state<2>(scene);
      const auto springs = make_pore_springs(scene, state);
      std::vector<int> label(state.size(), -1);
      int labels = 0;
      for (std::size_t i = 0; i < state.size(); ++i)
        if (!state.wall[i]) label[i] = state.cde[i], labels = std::max(labels, state.cde[i] + 1);
      long total = 0;
      for (int f : floppy_modes(scene, state, springs, label, labels, 400)) {
        EXPECT_GE(f, 0);
        total += f;
      }
      return total;
    };
    EXPECT_EQ(count(false), 0) << c.scene;
    EXPECT_EQ(count(true), c.without) << c.scene;
  }
}

// The assembled bound is a bound: never above the exact critical step of the set-up
// system (dense eigenvalues), and not far below it. The review measured the old pair
// estimate at 1/0.67, 1/0.51 and 1/0.85 of the exact step for these three.
TEST(RotationalBond, AssembledCriticalStepBoundsTheExactOne) {
  struct Case {
    const char* name;
    Scene<2> scene;
  };
  std::vector<Case> cases;
  cases.push_back(
      {"Fig. 3 column", load_scene(std::string(EDEM_CONFIGS) + "/scenes/fig3_case2.yaml")});
  cases.push_back({"Table 4 hexagonal block", test::scene_from(R"(
time: {dt: 1.0e-5, end: 1.0}
materials:
  m: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 6, ny: 5, r: 0.25, pattern: hexagonal, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
)")});
  cases.push_back({"Table 3 2x2 block", test::scene_from(R"(
time: {dt: 1.0e-5, end: 1.0}
materials:
  m: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 1.2e7, k_ps: 3.0e6, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
)")});
  for (const auto& c : cases) {
    const auto state = make_state<2>(c.scene);
    const auto springs = make_pore_springs(c.scene, state);
    const auto bound = critical_time_step(c.scene, state, springs);
    const double exact = dense_critical_dt(c.scene, state, springs);
    EXPECT_LE(bound.dt, exact) << c.name;
    EXPECT_GT(bound.dt, 0.5 * exact) << c.name;
    std::printf(
        "[ measured ] %s: bound / exact critical step = %.3f (pair estimate / exact %.3f)\n",
        c.name, bound.dt / exact, bound.pair_dt / exact);
  }
}

TEST(RotationalBond, RigidFitRecoversTurnMisfitAndSpin) {
  // A CDE turned rigidly by 2 pi + 1 (whole turns count, on the elements' branch), then
  // one element displaced by e: misfit and spin deviation as predicted.
  Simulation<2> sim(test::scene_from(kSquare));
  auto& s = sim.state();
  const double a = 2 * std::numbers::pi + 1.0;
  const Eigen::Rotation2Dd turn(a);
  for (std::size_t i = 0; i < 4; ++i) {
    s.x[i] = turn * s.x[i] + Eigen::Vector2d(5, 2);
    s.rotation[i] = a;
  }
  const std::vector<int> all{0, 1, 2, 3};
  auto fit = FractureMetrics<2>::rigid_fit(sim, all);
  EXPECT_NEAR(fit.rotation, a, 1e-12);
  EXPECT_LT(fit.misfit, 1e-12);
  EXPECT_LT(fit.spin_deviation, 1e-12);
  // Element 0 pushed out radially from the centre by e and spun by 0.1: the fit keeps its
  // turn (by symmetry) and the centre moves by e / 4; residuals e 3/4 once and e/4 three
  // times: rms = e sqrt((9 + 3) / 16 / 4) = e sqrt(3) / 4.
  const double e = 0.04;
  const Eigen::Vector2d out = (s.x[0] - fit.centre).normalized();
  s.x[0] += e * out;
  s.rotation[0] += 0.1;
  fit = FractureMetrics<2>::rigid_fit(sim, all);
  EXPECT_NEAR(fit.rotation, a, 1e-12);  // on the mean rotation's branch, the Procrustes angle
  EXPECT_NEAR(fit.misfit, e * std::sqrt(3.0) / 4, 1e-12);
  EXPECT_NEAR(fit.spin_deviation, 0.1, 1e-12);
}

}  // namespace
}  // namespace edem
