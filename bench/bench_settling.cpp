// Throughput: element-steps per second of a dense hexagonal lattice (touching) settling under
// gravity on a planar floor (Table 3 element-springs), with and without pore-springs
// between all touching elements, 300 steps into the settling, 200 steps timed; N = 1e3
// to 1e6, on 1 and 2 threads. Run: build/release/bench/edem_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>

#include "engine/simulation.hpp"
#include "scene/reader.hpp"
#include "settling_lattice.hpp"  // tests/: the scene, shared with the kernel tests

namespace {

edem::Simulation<2> settling_lattice(int n, bool bonded) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  return edem::Simulation<2>(
      edem::parse_scene(edem::test::settling_lattice_yaml(side, bonded), "bench"));
}

// One benchmark of a lattice, in either dimension, on `threads` threads.
template <int D>
void run(benchmark::State& state, edem::Simulation<D>& sim, int threads) {
  sim.set_threads(threads);
  const auto n = static_cast<double>(sim.state().size());
  // The lattice starts touching (spacing 2r), so every contact is loaded by gravity
  // within the first steps; every size is timed in the same state, 300 steps in, over
  // 200 steps run as `edem run` runs them (one advance() between outputs).
  constexpr int kSteps = 200;
  sim.advance(300);
  for (auto _ : state) sim.advance(kSteps);
  state.counters["elements"] = n;
  state.counters["steps"] = kSteps;  // per iteration
  state.counters["threads"] = static_cast<double>(sim.threads());
  state.counters["pore_springs"] = static_cast<double>(sim.pore_springs().size());
  state.counters["bytes_per_element"] = static_cast<double>(sim.memory_bytes()) / n;
  state.counters["neighbor_pairs"] = static_cast<double>(sim.contacts().pair_count());
  state.counters["lanes"] = sim.lanes();
  state.counters["element_steps_per_s"] = benchmark::Counter(
      n * kSteps * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// A lattice made by make(n, bonded) of the benchmark's first argument, on its second
// argument's threads.
template <class Make>
void run_lattice(benchmark::State& state, Make make, bool bonded) {
  auto sim = make(static_cast<int>(state.range(0)), bonded);
  run(state, sim, static_cast<int>(state.range(1)));
}

void BM_Settling(benchmark::State& state) { run_lattice(state, settling_lattice, false); }
void BM_SettlingBonded(benchmark::State& state) { run_lattice(state, settling_lattice, true); }

// The 3-D twin: a simple cubic lattice of touching r = 0.1 m spheres (side^3 of them)
// settling under gravity on a floor, the same Table 3 element-springs, dt = 1e-4 s; with
// pore-springs, every touching pair bonded (3 a sphere). Built in code: the scene reader
// is 2-D so far.
edem::Scene<3> cube_scene(int n, bool bonded) {
  using V3 = Eigen::Vector3d;
  const int side = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n))));
  edem::Scene<3> scene;
  scene.source = "bench (3-D)";
  edem::Material rock;
  rock.name = "rock", rock.rho = 2500, rock.k_en = 6.0e7, rock.k_es = 1.5e7;
  rock.eta_en = 3.0e3, rock.eta_es = 7.0e2, rock.mu = 1.0;
  scene.materials.push_back(rock);
  scene.dt = 1.0e-4;
  scene.t_end = 1.0;
  scene.gravity = V3(0, 0, -9.81);
  edem::PlanarWall<3> floor;
  floor.normal = V3::UnitZ();
  scene.planar_walls.push_back(floor);
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c) {
        edem::ElementSpec<3> e;
        e.id = (static_cast<std::int64_t>(a) * side + b) * side + c;
        e.x = V3(0.1 + 0.2 * a, 0.1 + 0.2 * b, 0.1 + 0.2 * c);
        e.r = 0.1;
        scene.elements.push_back(e);
      }
  if (bonded) {
    edem::PoreSpringSet set;
    set.name = "bond";
    set.k_pn = 1.2e7, set.k_ps = 3.0e6, set.beta = 1.5, set.cohesion = 7.0e6, set.mu = 1.0;
    scene.pore_spring_sets.push_back(set);
    edem::PoreSpringRule rule;
    rule.pairs = edem::PoreSpringRule::Pairs::Any;
    rule.gap = 0.001;
    scene.pore_spring_rules.push_back(rule);
  }
  return scene;
}
edem::Simulation<3> settling_cube(int n, bool bonded) {
  return edem::Simulation<3>(cube_scene(n, bonded));
}

void BM_Settling3D(benchmark::State& state) { run_lattice(state, settling_cube, false); }
void BM_Settling3DBonded(benchmark::State& state) { run_lattice(state, settling_cube, true); }
// The 3-D lattice on 4 lanes (AVX2) and on 8 (AVX-512, where the processor has it; the
// default there), one thread: what the wider lanes buy. The counter `lanes` says which
// ran.
void BM_Settling3DLanes(benchmark::State& state) {
  auto sim = settling_cube(static_cast<int>(state.range(0)), false);
  sim.use_lanes(static_cast<int>(state.range(1)));
  run(state, sim, 1);
}

// The 3-D lattice listed in a shuffled order (a fixed seed), one thread, as the scene gives
// it (second argument 0) and renumbered in cell order at set-up (1, as every scene from
// Scene::renumber_from elements on): what the renumbering buys a scene listed out of
// order (a random packing's places, a user's list).
void BM_Settling3DShuffled(benchmark::State& state) {
  auto scene = cube_scene(static_cast<int>(state.range(0)), false);
  std::mt19937 g(11);
  std::shuffle(scene.elements.begin(), scene.elements.end(), g);
  scene.renumber_from = state.range(1) ? 1 : scene.elements.size() + 1;
  edem::Simulation<3> sim(std::move(scene));
  state.counters["renumbered"] = sim.input_order().empty() ? 0 : 1;
  run(state, sim, 1);
}

// The cost of each contact slot (issue 29) against none: the unbonded lattices above
// (1e4 elements, one thread) with the scene's contact_law set to each variant, on the
// vector loops (every scene's default) but 1. 0: the paper's law; 1: the same on the
// scalar loops; 2: rolling, elastic-plastic; 3: rolling, constant; 4: Hertz-Mindlin;
// 5: Hertz-Mindlin with rolling (3-D: 2 and 5 with twisting too). Run with --benchmark_repetitions
// and --benchmark_enable_random_interleaving.
template <int D>
void set_slots(edem::Scene<D>& scene, int variant) {
  using Rolling = edem::law::LawOptions::Rolling;
  auto& law = scene.contact_law;
  law.options.rolling = variant == 3                   ? Rolling::Constant
                        : variant == 2 || variant == 5 ? Rolling::ElasticPlastic
                                                       : Rolling::Off;
  law.options.twisting = D == 3 && (variant == 2 || variant == 5);
  if (variant >= 4) law.normal = edem::ContactLaw::Normal::Hertz;
  for (auto& m : scene.materials) {
    m.mu_r = 0.1;
    m.youngs_modulus = 1.0e9, m.poisson_ratio = 0.3, m.restitution = 0.5;
  }
}
template <int D>
void run_slots(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  edem::Scene<D> scene;
  if constexpr (D == 2)
    scene = edem::parse_scene(edem::test::settling_lattice_yaml(100, false), "bench");
  else
    scene = cube_scene(10000, false);
  set_slots<D>(scene, variant);
  edem::Simulation<D> sim(std::move(scene));
  sim.use_simd_kernels(variant != 1);
  const auto n = static_cast<double>(sim.state().size());
  constexpr int kSteps = 200;
  sim.advance(300);
  for (auto _ : state) sim.advance(kSteps);
  state.counters["elements"] = n;
  state.counters["element_steps_per_s"] = benchmark::Counter(
      n * kSteps * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// The set-up of a 3-D random packing of about n spheres (r 4 to 6 mm, fraction 0.5, in a
// cube on a floor: the column collapse's grains), from the scene's text to a simulation
// ready to step: the packing, the checks and the critical time step. Its memory is the
// simulation's own bytes per element (the process's peak is the largest case's).
void BM_SetUp3DPacking(benchmark::State& state) {
  const auto n = static_cast<double>(state.range(0));
  // Mean sphere volume of r uniform in [4, 6] mm: 4/3 pi E[r^3], E[r^3] = (6^4 - 4^4) / (4 * 2).
  const double volume = 4.0 / 3.0 * 3.141592653589793 * 1.3e-7;
  const double side = std::cbrt(n * volume / 0.5);
  const std::string s = std::to_string(side);
  const std::string yaml = R"(dimension: 3
time: {dt: 6.0e-6, end: 1.0}
gravity: {vector: [0, 0, -9.81]}
materials:
  grain: {rho: 2500, k_en: 2.0e5, k_es: 1.0e5, eta_en: 3.6, eta_es: 1.8, mu: 0.5}
generators:
  - random_packing: {box: [[0, 0, 0], [)" +
                           s + ", " + s + ", " + s +
                           R"(]], radii: {range: [0.004, 0.006]}, fraction: 0.5, seed: 1,
                     material: grain}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: grain}
)";
  double elements = 0, bytes = 0;
  for (auto _ : state) {
    edem::Simulation<3> sim(edem::parse_scene<3>(yaml, "bench"));
    elements = static_cast<double>(sim.state().size());
    bytes = static_cast<double>(sim.memory_bytes());
    benchmark::DoNotOptimize(sim.critical_step());
  }
  state.counters["elements"] = elements;
  state.counters["bytes_per_element"] = bytes / elements;
  state.counters["elements_per_s"] = benchmark::Counter(
      elements * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SetUp3DPacking)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_ContactSlots(benchmark::State& state) { run_slots<2>(state); }
void BM_ContactSlots3D(benchmark::State& state) { run_slots<3>(state); }
BENCHMARK(BM_ContactSlots)
    ->DenseRange(0, 5)
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactSlots3D)
    ->DenseRange(0, 5)
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Settling)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SettlingBonded)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Settling3D)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Settling3DBonded)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Settling3DShuffled)
    ->ArgsProduct({{10000, 100000}, {0, 1}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Settling3DLanes)
    ->ArgsProduct({{10000, 100000}, {4, 8}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
