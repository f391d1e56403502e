// Throughput: element-steps per second of a dense hexagonal lattice (touching) settling under
// gravity on a planar floor (Table 3 element-springs), with and without pore-springs
// between all touching elements, 300 steps into the settling, 200 steps timed; N = 1e3
// to 1e6, on 1 and 2 threads. Run: build/release/bench/edem_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "edem/config.hpp"
#include "edem/simulation.hpp"
#include "settling_lattice.hpp"  // tests/: the scene, shared with the kernel tests

namespace {

edem::Simulation<2> settling_lattice(int n, bool bonded) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  return edem::Simulation<2>(
      edem::parse_scene(edem::test::settling_lattice_yaml(side, bonded), "bench"));
}

void run(benchmark::State& state, bool bonded) {
  auto sim = settling_lattice(static_cast<int>(state.range(0)), bonded);
  sim.set_threads(static_cast<int>(state.range(1)));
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
  state.counters["neighbor_pairs"] = static_cast<double>(sim.neighbors().entries().size());
  state.counters["element_steps_per_s"] = benchmark::Counter(
      n * kSteps * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Settling(benchmark::State& state) { run(state, false); }
void BM_SettlingBonded(benchmark::State& state) { run(state, true); }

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

}  // namespace

BENCHMARK_MAIN();
