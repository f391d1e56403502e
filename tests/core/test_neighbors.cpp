// The cell grid finds exactly the pairs an all-pairs search finds, and bodies are the
// connected components of intact pore-springs.
#include <gtest/gtest.h>

#include <random>

#include "analysis/bodies.hpp"
#include "engine/neighbor_list.hpp"
#include "support.hpp"

namespace edem {
namespace {

State<2> random_state(int n, unsigned seed, bool far_flung) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, 20), rad(0.05, 0.6);
  State<2> s;
  for (int i = 0; i < n; ++i) {
    s.x.emplace_back(pos(rng), pos(rng));
    s.radius.push_back(rad(rng));
    s.wall.push_back(i % 7 == 0);
  }
  if (far_flung) s.x[1] = {1e6, -3e5};  // must not blow up the grid or lose pairs
  return s;
}

TEST(NeighborGrid, FindsExactlyTheBruteForcePairs) {
  for (bool far : {false, true})
    for (double reach : {0.0, 0.1, 1.0}) {
      const auto s = random_state(600, 7, far);
      std::vector<std::pair<int, int>> brute;
      for (int i = 0; i < 600; ++i)
        for (int j = i + 1; j < 600; ++j) {
          if (s.wall[i] && s.wall[j]) continue;
          const double r = s.radius[i] + s.radius[j] + reach;
          if ((s.x[i] - s.x[j]).squaredNorm() < r * r) brute.emplace_back(i, j);
        }
      const auto grid = pairs_within(s, reach);
      EXPECT_GT(brute.size(), 100u);
      EXPECT_EQ(grid, brute) << "reach " << reach << " far " << far;
    }
}

TEST(Bodies, CountsConnectedComponentsOfIntactPoreSprings) {
  State<2> s;
  for (int i = 0; i < 6; ++i) {
    s.x.emplace_back(i, 0);
    s.radius.push_back(0.5);
    s.wall.push_back(i == 5);
  }
  std::vector<PoreSpring<2>> springs(4);
  springs[0].i = 0, springs[0].j = 1;
  springs[1].i = 1, springs[1].j = 2;
  springs[2].i = 3, springs[2].j = 4;
  springs[3].i = 4, springs[3].j = 5;  // to a wall element: does not join bodies
  auto b = find_bodies(s, springs);
  EXPECT_EQ(b.count, 2);
  EXPECT_EQ(b.body_of, (std::vector<int>{0, 0, 0, 1, 1, -1}));
  springs[1].intact = false;  // a crack splits the first CDE in two
  b = find_bodies(s, springs);
  EXPECT_EQ(b.count, 3);
  EXPECT_EQ(b.body_of, (std::vector<int>{0, 0, 1, 2, 2, -1}));
}

}  // namespace
}  // namespace edem
