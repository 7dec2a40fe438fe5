// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(GridStateSpace, ValidityIsMembershipOfF)
{
  // A closed courtyard (free, not in F) and a wall.
  auto g = ajl_test::makeOpenGrid(9, 9);
  for (int i = 5; i <= 7; ++i)
    for (int j = 5; j <= 7; ++j)
      if (i != 6 || j != 6)
        g.obstacle[g.geometry.linear(world::Cell{i, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const auto si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  ASSERT_NE(space, nullptr);
  ob::ScopedState<> s(si->getStateSpace());
  space->setCell(s.get(), world::Cell{1, 1});
  EXPECT_TRUE(si->isValid(s.get()));
  EXPECT_EQ(space->cellOf(s.get()), (world::Cell{1, 1}));
  space->setCell(s.get(), world::Cell{5, 5});
  EXPECT_FALSE(si->isValid(s.get()));
  space->setCell(s.get(), world::Cell{6, 6});  // courtyard
  EXPECT_FALSE(si->isValid(s.get()));
  EXPECT_EQ(space->indexOf(s.get()), -1);
}

TEST(GridStateSpace, NeighbourMotionsMatchStepAllowed)
{
  std::mt19937 rng(17);
  for (int trial = 0; trial < 10; ++trial)
  {
    const auto g = ajl_test::makeRandomGrid(rng, 14, 14, 0.35);
    const auto si = makeGridSpaceInformation(g.feasible);
    const auto* space = gridSpaceOf(si);
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    for (std::size_t k = 0; k < g.feasible.size(); ++k)
    {
      const world::Cell c = g.feasible.cell(k);
      space->setCell(a.get(), c);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const world::Cell nb{c.i + di, c.j + dj};
          if ((di == 0 && dj == 0) || !g.geometry.contains(nb))
            continue;
          space->setCell(b.get(), nb);
          const bool expected = g.feasible.contains(nb) && world::stepAllowed(g.geometry, g.obstacle, c, nb);
          EXPECT_EQ(si->checkMotion(a.get(), b.get()), expected);
        }
    }
  }
}

TEST(GridStateSpace, LongMotionThroughWallIsRejectedWithLastValidState)
{
  auto g = ajl_test::makeOpenGrid(10, 5);
  for (int j = 0; j < 4; ++j)
    g.obstacle[g.geometry.linear(world::Cell{5, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const auto si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), last(si->getStateSpace());
  space->setCell(a.get(), world::Cell{0, 1});
  space->setCell(b.get(), world::Cell{9, 1});
  std::pair<ob::State*, double> lv(last.get(), 0.0);
  EXPECT_FALSE(si->getMotionValidator()->checkMotion(a.get(), b.get(), lv));
  EXPECT_GT(lv.second, 0.0);
  EXPECT_LT(lv.second, 1.0);
  EXPECT_TRUE(si->isValid(last.get()));
  EXPECT_EQ(space->cellOf(last.get()), (world::Cell{4, 1}));
  // Over the top of the wall is free.
  space->setCell(a.get(), world::Cell{0, 4});
  space->setCell(b.get(), world::Cell{9, 4});
  EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

TEST(GridStateSpace, RrtStarRunsOnTheSameSpaceAndObjective)
{
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto g = ajl_test::makeOpenGrid(30, 30);
  for (int j = 0; j < 22; ++j)
    g.obstacle[g.geometry.linear(world::Cell{15, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  g.acquisition = Eigen::VectorXd::LinSpaced(g.feasible.size(), 0.0, 1.0);
  const auto si = makeGridSpaceInformation(g.feasible);
  og::SimpleSetup ss(si);
  ob::ScopedState<> s(si->getStateSpace()), t(si->getStateSpace());
  gridSpaceOf(si)->setCell(s.get(), world::Cell{2, 2});
  gridSpaceOf(si)->setCell(t.get(), world::Cell{27, 2});
  ss.setStartAndGoalStates(s, t, 1.0);
  ss.setOptimizationObjective(std::make_shared<AcquisitionCostObjective>(si, g.acquisition, 1.0, 0.5, true));
  auto rrt = std::make_shared<og::RRTstar>(si);
  rrt->setRange(10.0);
  ss.setPlanner(rrt);
  ss.solve(0.5);
  ASSERT_TRUE(ss.haveExactSolutionPath());
  EXPECT_TRUE(ss.getSolutionPath().check());  // every segment passes the grid motion validator
}
