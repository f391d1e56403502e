// Numerical stability at the extremes: each case ends in a stated outcome (refused at
// input, stopped as unstable, or finished with its energy balance bounded), never in
// silent garbage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace edem {
namespace {

// A 3 x 3 bonded hexagonal CDE (Table 1) in zero gravity, kicked into vibration.
const char* kLattice = R"(
time: {dt: 1.0e-4, end: 100}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 3, ny: 3, r: 0.5, pattern: hexagonal, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
)";

void kick(Scene<2>& scene) {
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = 1.7 * static_cast<double>(k);
    scene.elements[k].v = 0.3 * Eigen::Vector2d(std::sin(a), std::cos(a));
  }
}

enum class Outcome { Refused, Stopped, Bounded };

Outcome run_at(double fraction, bool force, int steps, double* error = nullptr) {
  const double crit = critical_time_step(test::scene_from(kLattice)).dt;
  char dt[64];
  std::snprintf(dt, sizeof dt, "time.dt=%.17g", fraction * crit);
  Scene<2> scene =
      test::scene_from(kLattice, {dt, force ? "time.force_dt=true" : "time.force_dt=false"});
  kick(scene);
  // The set-up refuses a scene's dt above the critical step (where it computes it).
  std::optional<Simulation<2>> run;
  try {
    run.emplace(scene);
  } catch (const ConfigError&) {
    return Outcome::Refused;
  }
  auto& sim = *run;
  double worst = 0;
  try {
    while (sim.steps() < steps) {
      sim.step();
      worst = std::max(worst, sim.balance_error());
    }
  } catch (const StabilityError&) {
    return Outcome::Stopped;
  }
  if (error) *error = worst;
  EXPECT_LE(worst, scene.energy_growth);  // a finished run is never garbage
  return Outcome::Bounded;
}

TEST(Extremes, TimeStepAtFractionsOfTheCriticalOne) {
  // Without force_dt the guard refuses anything above the critical step.
  EXPECT_EQ(run_at(1.1, false, 10), Outcome::Refused);
  EXPECT_EQ(run_at(2.0, false, 10), Outcome::Refused);
  EXPECT_NE(run_at(1.0, false, 10), Outcome::Refused);
  // Forced: far above is stopped as unstable; half the critical step is bounded.
  EXPECT_EQ(run_at(2.0, true, 20000), Outcome::Stopped);
  double error = 1;
  EXPECT_EQ(run_at(0.5, true, 20000, &error), Outcome::Bounded);
  std::printf("[ measured ] dt = 0.5 x critical: max energy balance error %.3g\n", error);
  // Near the limit either outcome is allowed, but the run_at check holds for a finish.
  for (double f : {0.9, 1.0, 1.1}) {
    const auto o = run_at(f, true, 20000, &error);
    std::printf("[ measured ] dt = %.1f x critical: %s\n", f,
                o == Outcome::Stopped ? "stopped" : "bounded");
  }
}

TEST(Extremes, StiffnessContrastBetweenAndInsideCdes) {
  for (double contrast : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
    char k[64];
    std::snprintf(k, sizeof k, "pore_spring_sets.between.k_pn=%g", 3.0e5 * contrast);
    auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 100}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
  between: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
  - lattice: {origin: [2, 0], nx: 2, ny: 2, r: 0.5, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
)",
                                  {k});
    scene.dt = 0.1 * critical_time_step(scene).dt;  // the stiffest spring decides
    kick(scene);
    Simulation<2> sim(scene);
    double worst = 0;
    while (sim.steps() < 20000) {
      sim.step();
      worst = std::max(worst, sim.balance_error());
    }
    EXPECT_LT(worst, 0.01) << "contrast " << contrast;
  }
}

TEST(Extremes, ZeroDampingForAMillionSteps) {
  // Only undamped pore-springs (elements 1 % apart): energy is conserved by the
  // scheme up to its bounded oscillation; no drift between the start and the end.
  auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 1000}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 3, ny: 3, r: 0.5, spacing: 1.01, pattern: hexagonal,
              material: m, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
)");
  scene.dt = 0.05 * critical_time_step(scene).dt;
  kick(scene);
  Simulation<2> sim(scene);
  const double e0 = sim.energy().mechanical();
  double worst = 0, early = 0, late = 0;
  const int n = 1000000, window = 10000;
  while (sim.steps() < n) {
    sim.step();
    const double e = sim.energy().mechanical();
    worst = std::max(worst, std::abs(e - e0) / e0);
    if (sim.steps() <= window) early += e / window;
    if (sim.steps() > n - window) late += e / window;
  }
  std::printf(
      "[ measured ] 1e6 undamped steps at 0.05 x critical: max |E - E0| / E0 = %.3g, "
      "drift of the mean over the run = %.3g\n",
      worst, std::abs(late - early) / e0);
  EXPECT_EQ(sim.energy().dissipated, 0.0);
  EXPECT_LT(worst, 2e-3);
  EXPECT_LT(std::abs(late - early) / e0, 1e-4);
}

// A bonded pair, element 1 moving away (tension) or towards (compression) element 0.
Simulation<2> bonded_pair(double beta, double cohesion, double mu, double v) {
  char yaml[1024];
  std::snprintf(yaml, sizeof yaml, R"(
time: {dt: 1.0e-4, end: 1}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  p: {k_pn: 3.0e5, k_ps: 1.5e5, beta: %.17g, cohesion: %.17g, mu: %.17g}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m}
  - {id: 1, x: [1, 0], r: 0.5, material: m, v: [%.17g, 0]}
pore_springs:
  - {list: [[0, 1]], set: p}
)",
                beta, cohesion, mu, v);
  return Simulation<2>(test::scene_from(yaml));
}

// Pushed together, the pair compresses, then rebounds: the spring must hold while the
// distance is below d0 and break in the first step it is above.
void expect_holds_in_compression_then_breaks(Simulation<2> sim, BreakMode mode) {
  auto distance = [&] { return (sim.state().x[1] - sim.state().x[0]).norm(); };
  bool compressed = false;
  while (sim.breaks().empty() && sim.steps() < 20000) {
    sim.step();
    if (sim.breaks().empty()) {
      ASSERT_LE(distance(), 1.0) << "intact in tension at step " << sim.steps();
      compressed |= distance() < 0.9999;  // peak v / omega = 8e-4 m
    }
  }
  EXPECT_TRUE(compressed);
  ASSERT_EQ(sim.breaks().size(), 1u);
  EXPECT_GT(distance(), 1.0);
  EXPECT_EQ(sim.breaks()[0].mode, mode);
}

TEST(Extremes, BetaOneBreaksAtTheFirstTensionAndHugeBetaNever) {
  auto first = bonded_pair(1.0, 1e12, 0.5, 1e-3);
  first.step();
  ASSERT_EQ(first.breaks().size(), 1u);
  EXPECT_EQ(first.breaks()[0].step, 1);
  EXPECT_EQ(first.breaks()[0].mode, BreakMode::Tension);
  // Compression (ratio < 1) holds; the rebound breaks it at its first step in tension.
  expect_holds_in_compression_then_breaks(bonded_pair(1.0, 1e12, 0.5, -0.1), BreakMode::Tension);
  auto never = bonded_pair(1e9, 1e12, 0.5, 20.0);  // amplitude v / omega = 0.23 m
  double longest = 0;
  while (never.steps() < 10000) {
    never.step();
    longest = std::max(longest, (never.state().x[1] - never.state().x[0]).norm());
  }
  EXPECT_TRUE(never.breaks().empty());
  EXPECT_GT(longest, 1.2);  // it did stretch by 20 %
}

TEST(Extremes, CohesionZeroAndHuge) {
  // C = 0: the Coulomb limit mu F_n is negative in tension, so the first tension
  // breaks the spring at the line's apex (a tensile strength of C / mu = 0), with no
  // tangential force: mode `apex`, not `shear`.
  auto weak = bonded_pair(1.5, 0.0, 0.5, 1e-3);
  weak.step();
  ASSERT_EQ(weak.breaks().size(), 1u);
  EXPECT_EQ(weak.breaks()[0].mode, BreakMode::Apex);
  EXPECT_EQ(weak.breaks()[0].fs, 0.0);
  // ... and under compression without shear it holds, until the rebound's first tension.
  expect_holds_in_compression_then_breaks(bonded_pair(1.5, 0.0, 0.5, -0.1), BreakMode::Apex);
  // C huge: a spring stretched 20 % (below beta) never fails in shear.
  auto strong = bonded_pair(1.5, 1e12, 0.5, 20.0);
  while (strong.steps() < 10000) strong.step();
  EXPECT_TRUE(strong.breaks().empty());
}

TEST(Extremes, RadiusRatioOneToTwentyInOneScene) {
  // A large disk (r = 1) and small ones (r = 0.05) bonded to it and to each other, spun in
  // zero gravity: the smallest element sets the critical step; momentum is conserved.
  auto scene = test::scene_from(R"(
time: {dt: 1.0e-5, end: 100}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, eta_en: 10, eta_es: 5, mu: 0.5}
pore_spring_sets:
  p: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 0, x: [0, 0], r: 1.0, material: m, cde: 0}
generators:
  - lattice: {origin: [-0.5, 1.05], nx: 11, ny: 1, r: 0.05, spacing: 0.1, material: m, cde: 0}
pore_springs:
  - {pairs: same_cde, gap: 0.01, set: p}
)");
  scene.dt = 0.2 * critical_time_step(scene).dt;
  scene.elements[0].omega = 1.0;
  Simulation<2> sim(scene);
  ASSERT_GT(sim.pore_springs().size(), 10u);
  const auto m0 = test::momentum(sim.state());
  double worst = 0;
  while (sim.steps() < 20000) {
    sim.step();
    worst = std::max(worst, sim.balance_error());
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(std::abs(test::momentum(sim.state()).l - m0.l) / std::abs(m0.l), 1e-9);
}

TEST(Extremes, ImpactTooFastIsStoppedNotTunnelled) {
  // Soft contact, fast approach: the overlap passes half a radius -> stopped.
  auto deep = test::scene_from(R"(
time: {dt: 1.0e-4, end: 1}
materials:
  m: {rho: 100, k_en: 1.0e3, mu: 0}
elements:
  - {id: 0, x: [-0.6, 0], r: 0.5, material: m, v: [20, 0]}
  - {id: 1, x: [0.6, 0], r: 0.5, material: m, v: [-20, 0]}
)");
  Simulation<2> a(deep);
  try {
    while (a.steps() < 10000) a.step();
    FAIL() << "a half-radius overlap went unnoticed";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("stability.max_overlap"), std::string::npos) << e.what();
  }
  // So fast that one step would carry an element through the other: stopped first.
  auto tunnel = deep;
  tunnel.elements[0].v = {5000, 0};
  tunnel.force_dt = true;
  Simulation<2> b(tunnel);
  try {
    b.step();
    FAIL() << "a tunnelling step went unnoticed";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("contacts could be missed"), std::string::npos)
        << e.what();
    // It names the half it compares with, and the radius that is half of (the smallest
    // radius of this scene).
    double r = 1e300;
    for (const auto& el : tunnel.elements) r = std::min(r, el.r);
    std::ostringstream half;
    half << "more than " << 0.5 * r << " m, half the smallest radius (" << r << " m)";
    EXPECT_NE(std::string(e.what()).find(half.str()), std::string::npos) << e.what();
  }
}

TEST(Extremes, SphereImpactTooFastIsStoppedAtTheSameStepByBothContactLoops) {
  // 3-D: the overlap passes half a radius -> stopped, by the vector contact law (one lane
  // of a group in use) and by the scalar one at the same step, with the same message.
  const auto scene = parse_scene<3>(R"(
dimension: 3
time: {dt: 1.0e-4, end: 1}
materials:
  m: {rho: 100, k_en: 1.0e3, mu: 0}
elements:
  - {id: 0, x: [-0.6, 0.1, 0], r: 0.5, material: m, v: [20, 0, 0]}
  - {id: 1, x: [0.6, 0, 0], r: 0.5, material: m, v: [-20, 0, 0]}
)",
                                    "deep3d.yaml");
  std::string message[2];
  std::int64_t stopped[2] = {-1, -1};
  for (int k = 0; k < 2; ++k) {
    Simulation<3> sim(scene);
    sim.use_simd_kernels(k == 0);
    try {
      while (sim.steps() < 10000) sim.step();
    } catch (const StabilityError& e) {
      message[k] = e.what();
      stopped[k] = sim.steps();
    }
    EXPECT_NE(message[k].find("stability.max_overlap"), std::string::npos) << message[k];
  }
  EXPECT_GT(stopped[0], 0);
  EXPECT_EQ(stopped[0], stopped[1]);
  EXPECT_EQ(message[0], message[1]);
}
}  // namespace
}  // namespace edem
