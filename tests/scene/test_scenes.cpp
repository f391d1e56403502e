// The paper's scenes and the CDE builders: counts, connectivity, reproducibility, the
// exact rigid-body answer of Fig. 3 case 2, and the energy balance of every scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/bodies.hpp"
#include "model/setup.hpp"
#include "scene/builders.hpp"
#include "support.hpp"

namespace edem {
namespace {

using test::kScenes;

// Every CDE label's elements form one body through their intact pore-springs.
void expect_cdes_connected(const Simulation<2>& sim) {
  const auto bodies = find_bodies(sim.state(), sim.pore_springs());
  std::map<int, std::set<int>> parts;
  for (std::size_t i = 0; i < sim.state().size(); ++i)
    if (sim.state().cde[i] >= 0 && !sim.state().wall[i])
      parts[sim.state().cde[i]].insert(bodies.body_of[i]);
  for (const auto& [cde, p] : parts)
    EXPECT_EQ(p.size(), 1u) << "CDE " << cde << " is not connected";
}

TEST(Builders, Fig10HasThePapersCountsExactly) {
  Simulation<2> sim(load_scene(kScenes + "fig10_irregular.yaml"));
  const auto& s = sim.state();
  int walls = 0, singles = 0;
  std::map<int, int> size;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.wall[i])
      ++walls;
    else if (s.cde[i] < 0)
      ++singles;
    else
      ++size[s.cde[i]];
  }
  EXPECT_EQ(s.size(), 178u);
  EXPECT_EQ(walls, 48);
  EXPECT_EQ(singles, 19);
  EXPECT_EQ(size.size(), 22u);
  for (const auto& [cde, n] : size) {
    EXPECT_GE(n, 3) << "CDE " << cde;
    EXPECT_LE(n, 11) << "CDE " << cde;
  }
  expect_cdes_connected(sim);
  // Both pore-spring sets are there: inside the CDEs and between touching CDEs.
  std::set<int> sets;
  for (const auto& p : sim.pore_springs()) sets.insert(p.set);
  EXPECT_EQ(sets.size(), 2u);
}

TEST(Builders, IrregularPartitionIsReproducibleAndSeeded) {
  ElementTemplate t;
  t.r = 0.25;
  IrregularPartition p{22, 3, 11, 19, 7};
  const auto a = irregular_blocks({0, 0}, 10, 13, 0.5, true, p, t, 0);
  const auto b = irregular_blocks({0, 0}, 10, 13, 0.5, true, p, t, 0);
  p.seed = 8;
  const auto c = irregular_blocks({0, 0}, 10, 13, 0.5, true, p, t, 0);
  std::vector<int> la, lb, lc;
  for (std::size_t i = 0; i < a.size(); ++i)
    la.push_back(a[i].cde), lb.push_back(b[i].cde), lc.push_back(c[i].cde);
  EXPECT_EQ(la, lb);
  EXPECT_NE(la, lc);
  p.singles = 200;  // more singles than elements: refused
  EXPECT_THROW(irregular_blocks({0, 0}, 10, 13, 0.5, true, p, t, 0), std::invalid_argument);
}

TEST(Builders, ShapesAndAssembliesHaveTheirCounts) {
  const auto scene = test::scene_from(R"(
time: {dt: 1.0e-4, end: 0.1}
materials:
  m: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7}
pore_spring_sets:
  in: {k_pn: 1.2e7, k_ps: 3.0e6, beta: 1.5, cohesion: 7.0e6}
generators:
  - hollow_square: {origin: [0, 0], n: 3, r: 0.25, material: m}
  - assembly: {pattern: running_bond, origin: [3, 0], rows: 4, columns: 3,
               block: {shape: rectangle, nx: 2, ny: 2}, r: 0.25, material: m}
  - polygon: {vertices: [[10, 0], [13, 0], [11.5, 2.5]], radii: [0.2, 0.1], material: m}
  - element_polyline: {points: [[-2, -1], [20, -1], [20, 3]], r: 0.25, material: m}
pore_springs:
  - {pairs: same_cde, gap: 0.025, set: in}
)");
  std::map<int, int> size;
  int walls = 0;
  for (const auto& e : scene.elements) {
    if (e.wall)
      ++walls;
    else
      ++size[e.cde];
  }
  EXPECT_EQ(size[0], 8);                  // the paper's 8-element square
  EXPECT_EQ(size.size(), 1u + 10u + 1u);  // hollow square, 3 + 2 + 3 + 2 blocks, polygon
  for (int c = 1; c <= 10; ++c) EXPECT_EQ(size[c], 4);
  EXPECT_GT(size[11], 20);       // the triangle holds circles of both radii
  EXPECT_EQ(walls, 45 + 9 - 1);  // 22 m / 0.5 + 1 and 4 m / 0.5 + 1, corner shared
  // Every polygon circle lies inside the triangle.
  for (const auto& e : scene.elements)
    if (e.cde == 11) {
      EXPECT_GE(e.x.y(), e.r - 1e-9);
      EXPECT_LE(e.x.x(), 13);
    }
  expect_cdes_connected(Simulation<2>(scene));
}

// Fig. 3 case 2: after the pulse the column's momentum is the pulse's impulse, its
// centre of mass moves in a straight line at J / M, and its angular momentum about the
// centre of mass is constant.
TEST(Scenes, Fig3Case2FliesAsOneRigidBody) {
  Simulation<2> sim(load_scene(kScenes + "fig3_case2.yaml"));
  const auto& s = sim.state();
  double M = 0;
  for (double m : s.mass) M += m;
  const double J = s.mass[0] * 98.1 * 0.25;  // element 0 is the top element (id 1000)
  ASSERT_EQ(s.id[0], 1000);
  auto centre = [&] {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) c += s.mass[i] * s.x[i] / M;
    return c;
  };
  auto spin = [&](const Eigen::Vector2d& c) {
    double l = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      l += s.mass[i] * cross(Eigen::Vector2d(s.x[i] - c), s.v[i]) + s.omega[i] / s.inv_inertia[i];
    return l;
  };
  while (sim.time() < 0.5 - 1e-12) sim.step();
  const auto c1 = centre();
  const double l1 = spin(c1), t1 = sim.time();
  EXPECT_GT(std::abs(l1), 100.0);  // it does spin
  while (sim.time() < 3.0 - 1e-12) sim.step();
  const auto p = test::momentum(s).p;
  EXPECT_LT(std::abs(p.x() - J) / J, 1e-6);
  EXPECT_LT(std::abs(p.y()) / J, 1e-6);
  const auto c2 = centre();
  EXPECT_LT((c2 - c1 - Eigen::Vector2d(J / M, 0) * (sim.time() - t1)).norm(),
            1e-6 * (c2 - c1).norm());
  EXPECT_LT(std::abs(spin(c2) - l1) / std::abs(l1), 1e-6);
  EXPECT_TRUE(sim.breaks().empty());
}

// Every shipped scene, shortened to 1 s (a 3-D scene to 2e6 element-steps, if fewer),
// keeps its energy balance within 1e-3 of its budget (the full runs of the study close to
// better than 2e-4: results/scenes.csv). Both dashpot schemes book their work exactly,
// so both close the balance (3-D runs the half-step scheme only).
// EDEM_SCENE_TEST_SCALE (default 1) shortens these runs further: the sanitizer build sets
// it (CMakePresets.json), where these runs look for memory errors along every scene's
// code paths, which the release build has already run to their full length.
template <int D>
double budgeted_end(const Scene<D>& scene, double end) {
  static const double scale = [] {
    const char* v = std::getenv("EDEM_SCENE_TEST_SCALE");
    return v ? std::clamp(std::atof(v), 1e-3, 1.0) : 1.0;
  }();
  end *= scale;
  if constexpr (D == 2) return end;
  return std::min(end, 2e6 * scale / static_cast<double>(scene.elements.size()) * scene.dt);
}

template <int D>
void check_balance(const std::filesystem::path& path, const char* scheme) {
  auto scene = load_scene<D>(path.string(), {std::string("time.dashpots=") + scheme});
  const double end = budgeted_end(scene, 1.0);
  Simulation<D> sim(load_scene<D>(
      path.string(), {"time.end=" + std::to_string(end), std::string("time.dashpots=") + scheme}));
  double worst = 0;
  while (sim.time() < end - 1e-12) {
    sim.advance(10);
    worst = std::max(worst, sim.balance_error());
  }
  EXPECT_LT(worst, 1e-3) << path.filename() << " " << scheme;
  EXPECT_GT(sim.energy().kinetic_translational + sim.energy().elastic_element, 0)
      << path.filename() << " did not move";
  std::printf("[ measured ] %s, %s: max energy balance error over %.3g s %.3g\n",
              path.filename().c_str(), scheme, end, worst);
}

TEST(Scenes, EveryScenesEnergyBalanceStaysBelowOnePerMille) {
  for (const char* scheme : {"half_step", "second_order"}) {
    int scenes = 0;
    for (const auto& f : std::filesystem::directory_iterator(kScenes)) {
      if (f.path().extension() != ".yaml") continue;
      if (scene_dimension(f.path().string()) == 3) {
        if (std::string(scheme) == "half_step") check_balance<3>(f.path(), scheme), ++scenes;
        continue;
      }
      ++scenes;
      check_balance<2>(f.path(), scheme);
    }
    EXPECT_EQ(scenes, std::string(scheme) == "half_step" ? 23 : 16);
  }
}

// The assembled bound is safe where the old pair estimate was not (the free column went
// unstable at 0.9 of it): every paper scene, run to its end (3-D: or 2e6 element-steps) at 0.9
// of the critical step, finishes without the stability guard stopping it.
template <int D>
void run_at_nine_tenths(const std::filesystem::path& path, const char* scheme) {
  auto scene = load_scene<D>(path.string(), {std::string("time.dashpots=") + scheme});
  const auto state = make_state<D>(scene);
  scene.dt = 0.9 * critical_time_step(scene, state, make_pore_springs(scene, state)).dt;
  scene.force_dt = true;
  scene.t_end = budgeted_end(scene, scene.t_end);
  Simulation<D> sim(scene);
  const auto steps = static_cast<std::int64_t>(std::ceil(scene.t_end / scene.dt));
  EXPECT_NO_THROW(sim.advance(steps)) << path.filename() << " " << scheme;
  std::printf("[ measured ] %s (%s) at 0.9 x critical (%.3g s): %lld steps, energy error %.3g\n",
              path.filename().c_str(), scheme, scene.dt, static_cast<long long>(sim.steps()),
              sim.balance_error());
}

TEST(Scenes, EveryPaperSceneIsStableAtNineTenthsOfTheCriticalStep) {
  for (const char* scheme : {"half_step", "second_order"})
    for (const auto& f : std::filesystem::directory_iterator(kScenes)) {
      if (f.path().extension() != ".yaml") continue;
      if (scene_dimension(f.path().string()) == 3) {
        if (std::string(scheme) == "half_step") run_at_nine_tenths<3>(f.path(), scheme);
      } else {
        run_at_nine_tenths<2>(f.path(), scheme);
      }
    }
}

}  // namespace
}  // namespace edem
