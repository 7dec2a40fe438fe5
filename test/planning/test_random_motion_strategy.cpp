// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include "active_jammer_localization/planning/path_budget.h"
#include "active_jammer_localization/planning/random_motion_strategy.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(RandomMotionStrategy, StaysInFAndMovesOnlyInFourDirections)
{
  std::mt19937 grid_rng(8);
  const auto g = ajl_test::makeRandomGrid(grid_rng, 30, 30, 0.35);
  ASSERT_GT(g.feasible.size(), 50u);
  RandomMotionStrategy rm{StrategyParams()};
  std::mt19937 rng(123);
  int agent = 0;
  int directions[4] = {0, 0, 0, 0};
  for (int it = 0; it < 200; ++it)
  {
    const StrategyResult r = rm.next(g.feasible, agent, Eigen::VectorXd(), rng);
    ASSERT_EQ(r.path.size(), 51u);  // delta = 50 steps
    EXPECT_EQ(r.path.front(), agent);
    for (std::size_t s = 1; s < r.path.size(); ++s)
    {
      const world::Cell a = g.feasible.cell(r.path[s - 1]);
      const world::Cell b = g.feasible.cell(r.path[s]);
      ASSERT_EQ(std::abs(a.i - b.i) + std::abs(a.j - b.j), 1);
      ASSERT_TRUE(g.feasible.contains(b));
      ++directions[b.i > a.i ? 0 : (b.i < a.i ? 1 : (b.j > a.j ? 2 : 3))];
    }
    EXPECT_EQ(r.waypoints, subsampleWaypoints(r.path, 2));
    EXPECT_EQ(r.agent, r.path.back());
    EXPECT_DOUBLE_EQ(r.length_m, 50 * g.geometry.resolution);
    agent = r.agent;
  }
  for (int d : directions)
    EXPECT_GT(d, 1000);  // all four directions are used (10000 steps)
}

TEST(RandomMotionStrategy, SameSeedSameWalk)
{
  const auto g = ajl_test::makeOpenGrid(20, 20);
  RandomMotionStrategy rm{StrategyParams()};
  std::mt19937 a(5), b(5);
  EXPECT_EQ(rm.next(g.feasible, 7, Eigen::VectorXd(), a).path, rm.next(g.feasible, 7, Eigen::VectorXd(), b).path);
}

TEST(RandomMotionStrategy, CellWithoutFourNeighboursStays)
{
  const auto g = ajl_test::makeOpenGrid(1, 1);
  RandomMotionStrategy rm{StrategyParams()};
  std::mt19937 rng(0);
  const StrategyResult r = rm.next(g.feasible, 0, Eigen::VectorXd(), rng);
  EXPECT_EQ(r.status, PlanStatus::kNoMotion);
  EXPECT_EQ(r.path, IndexPath{0});
  EXPECT_EQ(r.waypoints.size(), 2u);
}
