// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "active_jammer_localization/planning/path_budget.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

namespace
{
IndexPath iota(int n)
{
  IndexPath p(n);
  std::iota(p.begin(), p.end(), 100);
  return p;
}
}  // namespace

TEST(PathBudget, CutKeepsThePrefixOfBudgetSteps)
{
  const IndexPath p = iota(81);  // 80 steps
  const IndexPath cut = cutPath(p, 50);
  ASSERT_EQ(cut.size(), 51u);
  EXPECT_TRUE(std::equal(cut.begin(), cut.end(), p.begin()));
  EXPECT_EQ(cutPath(p, 50.9).size(), 51u);  // fractional budgets are floored
  EXPECT_EQ(cutPath(p, kInfiniteBudget), p);
  EXPECT_EQ(cutPath(p, 80), p);
  EXPECT_EQ(cutPath(p, 500), p);
  EXPECT_EQ(cutPath(p, 0), IndexPath{100});
  EXPECT_THROW(cutPath(p, -1), std::invalid_argument);
  EXPECT_THROW(cutPath(p, std::nan("")), std::invalid_argument);
}

TEST(PathBudget, SubsampleIsUniformAndEndsAtTheCutEnd)
{
  const IndexPath p = iota(51);  // 50 steps, delta = 50
  EXPECT_EQ(subsampleWaypoints(p, 2), (IndexPath{125, 150}));
  EXPECT_EQ(subsampleWaypoints(p, 5), (IndexPath{110, 120, 130, 140, 150}));
  EXPECT_EQ(subsampleWaypoints(p, 1), (IndexPath{150}));
  EXPECT_EQ(subsampleWaypoints(iota(4), 2), (IndexPath{102, 103}));  // 3 steps: ceil(1.5) = 2, 3
  // Shorter than b_n steps: cells repeat, still b_n readings, never the start.
  EXPECT_EQ(subsampleWaypoints(iota(2), 3), (IndexPath{101, 101, 101}));
  EXPECT_EQ(subsampleWaypoints(iota(1), 2), (IndexPath{100, 100}));
  for (int steps = 1; steps < 40; ++steps)
    for (int count = 1; count < 8; ++count)
    {
      const IndexPath w = subsampleWaypoints(iota(steps + 1), count);
      ASSERT_EQ(static_cast<int>(w.size()), count);
      EXPECT_EQ(w.back(), 100 + steps);
      for (std::size_t m = 1; m < w.size(); ++m)
        EXPECT_GE(w[m], w[m - 1]);
      EXPECT_GT(w.front(), 100);
    }
  EXPECT_THROW(subsampleWaypoints(p, 0), std::invalid_argument);
  EXPECT_THROW(subsampleWaypoints(IndexPath{}, 2), std::invalid_argument);
}

TEST(PathBudget, PathLengthCountsDiagonals)
{
  const auto g = ajl_test::makeOpenGrid(4, 4, 2.0);
  const GridGraph graph(g.feasible);
  const IndexPath p{graph.indexOf(world::Cell{0, 0}), graph.indexOf(world::Cell{1, 1}), graph.indexOf(world::Cell{2, 1})};
  EXPECT_NEAR(pathLengthMetres(graph, p), 2.0 * std::sqrt(2.0) + 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(pathLengthMetres(graph, IndexPath{3}), 0.0);
}
