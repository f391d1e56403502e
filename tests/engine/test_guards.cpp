// The run's guards: bad input is refused (exit 2, nothing written) and a run that goes
// wrong either way is stopped (exit 3, nothing written), never finished as a result.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "model/critical_step.hpp"
#include "model/setup.hpp"
#include "support.hpp"

namespace fs = std::filesystem;

namespace edem {
namespace {

using test::fresh_dir;
using test::run_edem;
using test::slurp;

fs::path write_scene(const std::string& name, const std::string& yaml) {
  const auto p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << yaml;
  return p;
}

// The issue's case: one disk resting on a wall element, forced to 1.55x the critical
// step. The balance goes wrong by losing energy (the residual is negative), which the
// old guard, looking for created energy only, let finish with exit 0 and an energy
// error of 0.59 in its summary.
const char* kRestingOnAWallElement = R"(
time: {dt: 0.05, end: 5.0, force_dt: true}
gravity: {magnitude: 9.81}
materials:
  m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m, wall: true}
  - {id: 1, x: [0, 0.999], r: 0.5, material: m}
)";

TEST(Guards, EnergyLostBeyondTheLimitStopsTheRun) {
  const auto scene = write_scene("resting", kRestingOnAWallElement);
  const auto out = fresh_dir("resting");
  const auto r = run_edem("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("energy vanished"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "series.csv"));
  // The same check the outputs report: a run that finishes never reports more.
  auto s = parse_scene(kRestingOnAWallElement, "resting.yaml");
  s.dt = 0.01;  // 0.31 x critical
  Simulation<2> sim(s);
  double worst = 0;
  while (sim.steps() < 500) sim.step(), worst = std::max(worst, sim.balance_error());
  EXPECT_LT(worst, s.energy_growth);
  fs::remove_all(out);
  fs::remove(scene);
}

// A free-falling bonded pair beside a free-falling bystander, at a step just above the
// pair's exact critical step: its vibration grows by a few per cent per step from a
// tiny seed, while the falling mass's released energy (the budget) grows as t^2. The
// growth test stops it while the balance error is still small; the budget test alone
// would let it run until the vibration holds half the falling mass's energy.
const char* kFallingPair = R"(
time: {dt: 1.0e-4, end: 100, force_dt: true}
gravity: {magnitude: 9.81}
materials:
  m: {rho: 100, k_en: 3.0e9, k_es: 1.5e9, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 3.0e9, k_ps: 1.5e9, beta: 1.5, cohesion: 7.0e12, mu: 1.0}
elements:
  - {id: 1, x: [0, 0], r: 0.5, material: m, v: [0, 1.0e-6]}
  - {id: 2, x: [1.01, 0], r: 0.5, material: m, v: [-1.0e-6, 0], omega: 1.0e-6}
  - {id: 3, x: [50, 0], r: 5, material: m}
pore_springs:
  - {pairs: any, gap: 0.02, set: bond}
)";

struct GrowthRun {
  bool stopped = false;
  std::string message;
  double error = 0;  // balance error at the stop (or the end)
  std::int64_t steps = 0;
};

GrowthRun run_falling_pair(double fraction, std::int64_t steps) {
  auto scene = parse_scene(kFallingPair, "pair.yaml");
  const auto state = make_state<2>(scene);
  scene.dt = fraction * dense_critical_dt(scene, state, make_pore_springs(scene, state));
  Simulation<2> sim(scene);
  GrowthRun r;
  try {
    while (sim.steps() < steps) sim.advance(10);
  } catch (const StabilityError& e) {
    r.stopped = true;
    r.message = e.what();
  }
  r.error = sim.balance_error();
  r.steps = sim.steps();
  return r;
}

TEST(Guards, AGrowingOscillationIsStoppedLongBeforeTheBudgetLimit) {
  const auto above = run_falling_pair(1.00002, 200000);
  ASSERT_TRUE(above.stopped);
  EXPECT_NE(above.message.find("growing"), std::string::npos) << above.message;
  EXPECT_LT(above.error, 0.1) << above.message;  // the budget test alone: 0.5
  std::printf("[ measured ] 1.00002 x exact critical step: stopped at step %lld, error %.3g: %s\n",
              static_cast<long long>(above.steps), above.error, above.message.c_str());
  // Just below the limit nothing grows, and nothing is stopped.
  const auto below = run_falling_pair(0.999, 20000);
  EXPECT_FALSE(below.stopped) << below.message;
  EXPECT_LT(below.error, 1e-6);
}

// time.end is reached: a run of 0.1 s at dt = 0.03 s ends at 0.12 s (4 steps, rounded up,
// said in the log and in summary.json) rather than stopping short at 0.09 s.
TEST(Guards, TheRunReachesTimeEnd) {
  const auto scene = write_scene("end", R"(
time: {dt: 0.03, end: 0.1}
gravity: {magnitude: 9.81}
materials:
  m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
elements:
  - {id: 1, x: [0, 2], r: 0.5, material: m}
)");
  const auto out = fresh_dir("end");
  const auto r = run_edem("run " + scene.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the run ends at 0.12 s (4 steps)"), std::string::npos) << r.output;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"t_end\": 0.12"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"t_end_requested\": 0.1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\": 4,"), std::string::npos) << summary;
  // A whole number of steps up to round-off is not rounded up: 4.0 / 5e-5 is 80000 steps.
  auto paper = parse_scene("time: {dt: 5.0e-5, end: 4.0}\n" + std::string(R"(
materials: {m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}}
elements: [{id: 1, x: [0, 2], r: 0.5, material: m}]
)"),
                           "paper.yaml");
  EXPECT_EQ(step_count(paper), 80000);
  // A step longer than the run is bad input, named at time.end.
  fs::remove_all(out);
  const auto bad = run_edem("run " + scene.string() + " --out " + out.string() +
                            " --set time.dt=0.2 --set time.force_dt=true");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("key 'time.end': time.end = 0.1 s is shorter than one step"),
            std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
  fs::remove(scene);
}

// An element starting inside a planar wall is held to the tolerance of element pairs
// (1 % of its radius), named with the wall and the element, and refused with exit 2
// before anything runs, by `check` as by `run`.
TEST(Guards, InitialOverlapWithAPlanarWallIsBadInput) {
  for (const char* y : {"0.45", "0.0", "0.496"}) {
    const auto scene = write_scene("wall", std::string(R"(
time: {dt: 1.0e-3, end: 0.1}
gravity: {magnitude: 9.81}
materials:
  m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
elements:
  - {id: 7, x: [0, )") + y + R"(], r: 0.5, material: m}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: m}
)");
    const bool within = std::string(y) == "0.496";  // 0.8 % overlap
    for (const char* cmd : {"check ", "run "}) {
      const auto out = fresh_dir("wall");
      const auto r =
          run_edem(cmd + scene.string() + (cmd[0] == 'r' ? " --out " + out.string() : ""));
      if (within) {
        EXPECT_EQ(r.exit_code, 0) << y << ": " << r.output;
      } else {
        EXPECT_EQ(r.exit_code, 2) << y << ": " << r.output;
        EXPECT_NE(r.output.find(":9:5: key 'planar_walls[0]': element 7 overlaps planar_walls[0]"),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(out / "summary.json"));
      }
      fs::remove_all(out);
    }
    fs::remove(scene);
  }
  // A segment wall too.
  EXPECT_THROW(parse_scene(R"(
time: {dt: 1.0e-3, end: 0.1}
materials: {m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}}
elements: [{id: 1, x: [1, 0.4], r: 0.5, material: m}]
planar_walls: [{type: segment, from: [0, 0], to: [2, 0], material: m}]
)",
                           "seg.yaml"),
               ConfigError);
}
}  // namespace
}  // namespace edem
