// Renumbering at set-up (Simulation, cell_order in setup.hpp): the elements in cell order
// for the pair loops, the outputs in the scene's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "model/setup.hpp"
#include "scene/reader.hpp"
#include "settling_lattice.hpp"

namespace edem {
namespace {

// An n x n x n simple cubic lattice listed in a shuffled order (a fixed seed).
Scene<3> shuffled_cube(int n, bool bonded) {
  auto scene = parse_scene<3>(test::settling_cube_yaml(n, n, n, bonded), "cube.yaml");
  std::mt19937 g(11);
  std::shuffle(scene.elements.begin(), scene.elements.end(), g);
  return scene;
}

// The lattice cell (a, b, c) of an element of the r = 0.1, spacing 0.2 lattice.
std::array<int, 3> cell_of(const ElementSpec<3>& e) {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround((e.x[k] - 0.1) / 0.2));
  return c;
}

TEST(Renumber, CellOrderSortsAShuffledLatticeXFastest) {
  // A mean diameter is the lattice's spacing: each sphere has a cell of its own, so the
  // cell order of the shuffled lattice is the lattice itself, x fastest, then y, then z.
  const int n = 9;
  const auto scene = shuffled_cube(n, false);
  const auto order = cell_order<3>(scene.elements);
  ASSERT_EQ(order.size(), scene.elements.size());
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  for (std::size_t p = 0; p < order.size(); ++p) {
    const auto c = cell_of(scene.elements[order[p]]);
    const int q = static_cast<int>(p);
    ASSERT_EQ(c[0], q % n) << p;
    ASSERT_EQ(c[1], q / n % n) << p;
    ASSERT_EQ(c[2], q / (n * n)) << p;
  }
  // Within a cell, the scene's order: two spheres in one cell keep theirs.
  std::vector<ElementSpec<3>> two(3);
  for (auto& e : two) e.r = 1;
  two[0].x = {10, 0, 0}, two[1].x = {0.1, 0, 0}, two[2].x = {0.2, 0, 0};
  EXPECT_EQ(cell_order<3>(two), (std::vector<int>{1, 2, 0}));
}

TEST(Renumber, ARenumberedRunIsTheSameRunInCellOrder) {
  // The shuffled bonded lattice run with and without renumbering: the same motion (to
  // the round-off of sums taken in another order), the same pore-springs and energies;
  // input_order maps each element of the scene to its place in the state.
  auto scene = shuffled_cube(8, true);
  scene.renumber_from = 1;
  Simulation<3> renumbered(scene);
  scene.renumber_from = scene.elements.size() + 1;
  Simulation<3> plain(scene);
  EXPECT_TRUE(plain.input_order().empty());
  const auto& order = renumbered.input_order();
  ASSERT_EQ(order.size(), scene.elements.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    ASSERT_EQ(renumbered.state().id[order[k]], scene.elements[k].id);
  // In cell order, a pore-spring joins elements near in memory: at most a layer apart
  // (64 spheres), where the shuffled order scatters them.
  int worst = 0;
  for (const auto& p : renumbered.pore_springs()) worst = std::max(worst, std::abs(p.i - p.j));
  EXPECT_LE(worst, 64);
  ASSERT_EQ(renumbered.pore_springs().size(), plain.pore_springs().size());
  for (auto* sim : {&renumbered, &plain}) sim->advance(400);
  double worst_dx = 0, worst_dv = 0, v_scale = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    worst_dx = std::max(worst_dx, (renumbered.state().x[i] - plain.state().x[k]).norm());
    worst_dv = std::max(worst_dv, (renumbered.state().v[i] - plain.state().v[k]).norm());
    v_scale = std::max(v_scale, plain.state().v[k].norm());
  }
  EXPECT_GT(v_scale, 1e-3);  // it moved: the lattice settles
  EXPECT_LT(worst_dx, 1e-12);
  EXPECT_LT(worst_dv, 1e-7 * v_scale);  // stiff springs ring: round-off, not a wrong place
  const double e = plain.energy().elastic_pore;
  EXPECT_GT(e, 0.0);
  EXPECT_NEAR(renumbered.energy().elastic_pore, e, 1e-9 * e);
  EXPECT_EQ(renumbered.breaks().size(), plain.breaks().size());
}

TEST(Renumber, ACheckpointResumesInItsOrderAndIsRefusedByAnother) {
  // A renumbered run's checkpoint restored into the same set-up continues bit for bit; a
  // set-up that keeps the scene's order refuses it, saying why (its arrays would be read
  // into the wrong elements).
  auto scene = shuffled_cube(5, false);
  scene.renumber_from = 1;
  Simulation<3> run(scene);
  run.advance(20);
  std::stringstream bytes;
  CheckpointWriter w(bytes);
  run.save(w);
  Simulation<3> resumed(scene);
  {
    std::stringstream in(bytes.str());
    CheckpointReader r(in);
    resumed.restore(r);
  }
  run.advance(30);
  resumed.advance(30);
  for (std::size_t i = 0; i < run.state().size(); ++i) {
    ASSERT_EQ(run.state().x[i], resumed.state().x[i]) << i;
    ASSERT_EQ(run.state().v[i], resumed.state().v[i]) << i;
  }
  scene.renumber_from = scene.elements.size() + 1;
  Simulation<3> plain(scene);
  std::stringstream in(bytes.str());
  CheckpointReader r(in);
  try {
    plain.restore(r);
    FAIL() << "a checkpoint in another order was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another order"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace edem
