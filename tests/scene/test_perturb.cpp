// The seeded perturbation of the initial state (`perturb`) that ensembles of chaotic runs
// are made of: reproducible, bounded, order-independent, and it neither makes nor loses
// a bond.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/errors.hpp"
#include "model/setup.hpp"
#include "support.hpp"

namespace edem {
namespace {

using test::kFig10;

std::vector<std::pair<std::int64_t, std::int64_t>> bonded_ids(const Simulation<2>& sim) {
  std::vector<std::pair<std::int64_t, std::int64_t>> ids;
  for (const auto& p : sim.pore_springs())
    ids.emplace_back(sim.state().id[p.i], sim.state().id[p.j]);
  return ids;
}

TEST(Perturb, SeededBoundedAndReproducible) {
  const auto base = load_scene(kFig10);
  const auto a = load_scene(kFig10, {"perturb.seed=3", "perturb.amplitude=0.004"});
  const auto again = load_scene(kFig10, {"perturb.seed=3", "perturb.amplitude=0.004"});
  const auto other = load_scene(kFig10, {"perturb.seed=4", "perturb.amplitude=0.004"});
  const auto s0 = make_state<2>(base), s1 = make_state<2>(a), s2 = make_state<2>(again),
             s3 = make_state<2>(other);
  double mean = 0;
  int mobile = 0, differs = 0;
  for (std::size_t i = 0; i < s0.size(); ++i) {
    const double moved = (s1.x[i] - s0.x[i]).norm();
    EXPECT_EQ(s1.x[i], s2.x[i]) << "the same seed gives the same places";
    if (s0.wall[i]) {
      EXPECT_EQ(moved, 0) << "wall elements stay";
      continue;
    }
    EXPECT_LE(moved, 0.004 * s0.radius[i] * (1 + 1e-12));
    mean += moved / (0.004 * s0.radius[i]);
    ++mobile;
    differs += s3.x[i] != s1.x[i];
  }
  // Uniform in a disc: the mean distance is 2/3 of its radius (130 draws: within 10 %).
  EXPECT_NEAR(mean / mobile, 2.0 / 3.0, 0.07);
  EXPECT_EQ(differs, mobile);
  // The draw belongs to the element (its id), not to its place in the list.
  auto reversed = a;
  std::reverse(reversed.elements.begin(), reversed.elements.end());
  const auto sr = make_state<2>(reversed);
  std::map<std::int64_t, Eigen::Vector2d> at;
  for (std::size_t i = 0; i < s1.size(); ++i) at[s1.id[i]] = s1.x[i];
  for (std::size_t i = 0; i < sr.size(); ++i) EXPECT_EQ(sr.x[i], at[sr.id[i]]);
}

TEST(Perturb, KeepsEveryBondAndStartsItStressFree) {
  Simulation<2> base(load_scene(kFig10));
  Simulation<2> jittered(load_scene(kFig10, {"perturb.seed=1", "perturb.amplitude=0.004"}));
  EXPECT_EQ(bonded_ids(base), bonded_ids(jittered));
  EXPECT_EQ(jittered.energy().elastic_pore, 0);
  EXPECT_NE(base.state().x[60], jittered.state().x[60]);
  // Amplitude 0 is the unperturbed scene, whatever the seed.
  Simulation<2> zero(load_scene(kFig10, {"perturb.seed=9", "perturb.amplitude=0"}));
  EXPECT_EQ(zero.state().x, base.state().x);
}

// The ensembles' jitter (1e-5 r) squeezes Fig. 2's touching block by so little that its
// element-springs store nothing that matters against the drop; 1e-3 r stores enough to
// crack the weak bonds before the block lands.
TEST(Perturb, TheEnsemblesJitterLoadsNothingAtTheStart) {
  const std::string fig2 = std::string(EDEM_CONFIGS) + "/scenes/fig2_continuous_to_discrete.yaml";
  auto stored = [&](const char* amplitude) {
    Simulation<2> sim(
        load_scene(fig2, {"perturb.seed=1", std::string("perturb.amplitude=") + amplitude}));
    double mass = 0;
    for (double m : sim.state().mass) mass += m;
    return sim.energy().elastic_element / (mass * 9.81 * 2.0);  // against the 2 m drop
  };
  const double small = stored("1.0e-5"), large = stored("1.0e-3");
  std::printf(
      "[ measured ] Fig. 2 block: element-spring energy at the start / drop energy: %.3g at 1e-5 "
      "r, %.3g at 1e-3 r\n",
      small, large);
  EXPECT_LT(small, 1e-6);
  EXPECT_GT(large, 1e3 * small);
}

TEST(Perturb, BadValuesAreRefusedWithTheirKey) {
  auto message = [](const std::string& set) {
    try {
      load_scene(kFig10, {set});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("perturb.amplitude=0.6").find("key 'perturb.amplitude': must be below 0.5"),
            std::string::npos);
  EXPECT_NE(message("perturb.seed=-1").find("key 'perturb.seed'"), std::string::npos);
  EXPECT_NE(message("perturb.sed=1").find("key 'perturb.sed': unknown key"), std::string::npos);
  // A jitter that pushes touching elements into each other beyond the tolerance.
  EXPECT_NE(message("perturb.amplitude=0.2").find("overlap"), std::string::npos);
}

}  // namespace
}  // namespace edem
