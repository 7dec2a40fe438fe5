// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "active_jammer_localization/planning/grid_graph.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(GridGraph, OpenGridNeighbourCounts)
{
  const auto g = ajl_test::makeOpenGrid(3, 3);
  const GridGraph graph(g.feasible);
  ASSERT_EQ(graph.size(), 9u);
  const int centre = graph.indexOf(world::Cell{1, 1});
  const int corner = graph.indexOf(world::Cell{0, 0});
  EXPECT_EQ(graph.orthogonalEnd(centre) - graph.neighbourBegin(centre), 4u);
  EXPECT_EQ(graph.neighbourEnd(centre, 8) - graph.neighbourBegin(centre), 8u);
  EXPECT_EQ(graph.neighbourEnd(corner, 4) - graph.neighbourBegin(corner), 2u);
  EXPECT_EQ(graph.neighbourEnd(corner, 8) - graph.neighbourBegin(corner), 3u);
  EXPECT_EQ(graph.edgeCount(), 2u * (12 + 8));  // 12 orthogonal + 8 diagonal undirected edges
}

TEST(GridGraph, NeighboursMatchStepAllowedOnRandomGrids)
{
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial)
  {
    const auto g = ajl_test::makeRandomGrid(rng, 15, 12, 0.35);
    const GridGraph graph(g.feasible);
    ASSERT_EQ(graph.size(), g.feasible.size());
    for (int k = 0; k < static_cast<int>(graph.size()); ++k)
    {
      EXPECT_EQ(graph.cell(k), g.feasible.cell(k));
      std::set<int> listed;
      for (auto e = graph.neighbourBegin(k); e < graph.neighbourEnd(k, 8); ++e)
      {
        const int nb = graph.neighbour(e);
        listed.insert(nb);
        const bool orth = e < graph.orthogonalEnd(k);
        const world::Cell a = graph.cell(k), b = graph.cell(nb);
        EXPECT_EQ(std::abs(a.i - b.i) + std::abs(a.j - b.j), orth ? 1 : 2);
      }
      std::set<int> expected;
      const world::Cell c = g.feasible.cell(k);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const world::Cell nb{c.i + di, c.j + dj};
          if ((di || dj) && g.feasible.contains(nb) && world::stepAllowed(g.geometry, g.obstacle, c, nb))
            expected.insert(g.feasible.indexOf(nb));
        }
      EXPECT_EQ(listed, expected);
    }
  }
}

TEST(GridGraph, NoDiagonalAcrossObstacleCorner)
{
  auto g = ajl_test::makeOpenGrid(3, 3);
  g.obstacle[g.geometry.linear(world::Cell{1, 0})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const GridGraph graph(g.feasible);
  const int a = graph.indexOf(world::Cell{0, 0});
  const int b = graph.indexOf(world::Cell{1, 1});
  const int c = graph.indexOf(world::Cell{0, 1});
  EXPECT_FALSE(graph.stepAllowed(a, b));
  EXPECT_TRUE(graph.stepAllowed(a, c));
  EXPECT_EQ(graph.indexOf(world::Cell{1, 0}), -1);
  EXPECT_EQ(graph.indexOf(world::Cell{-1, 0}), -1);
  EXPECT_EQ(graph.nearestIndex(world::Cell{1, 0}) >= 0, true);
  EXPECT_EQ(graph.nearestIndex(world::Cell{10, 10}), graph.indexOf(world::Cell{2, 2}));
}
