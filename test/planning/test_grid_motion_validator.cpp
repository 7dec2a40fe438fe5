// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include <ompl/base/ScopedState.h>

#include "active_jammer_localization/planning/grid_motion_validator.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(GridMotionValidator, NeighbourMotionsMatchStepAllowed)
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

TEST(GridMotionValidator, LongMotionThroughWallIsRejectedWithLastValidState)
{
  auto g = ajl_test::makeOpenGrid(10, 5);
  for (int j = 0; j < 4; ++j)
    g.obstacle[g.geometry.linear(world::Cell{5, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const auto si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  ASSERT_NE(dynamic_cast<const GridMotionValidator*>(si->getMotionValidator().get()), nullptr);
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

namespace
{
/** checkMotion from (u1, v1) to (u2, v2) [cells of 1 m] on an open 5 x 3 grid with one building. */
bool validWith(const world::Cell& blocked, double u1, double v1, double u2, double v2)
{
  auto g = ajl_test::makeOpenGrid(5, 3, 1.0);
  g.obstacle[g.geometry.linear(blocked)] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const auto si = makeGridSpaceInformation(g.feasible);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  a[0] = u1;
  a[1] = v1;
  b[0] = u2;
  b[1] = v2;
  return si->checkMotion(a.get(), b.get());
}
}  // namespace

TEST(GridMotionValidator, SlantedMotionMayNotTouchAnObstacleCell)
{
  // From (0.5, 0.2) to (3.5, 1.6) the segment touches (0,0), (1,0), (2,0), (2,1), (3,1).
  EXPECT_TRUE(validWith({1, 1}, 0.5, 0.2, 3.5, 1.6));
  EXPECT_TRUE(validWith({3, 0}, 0.5, 0.2, 3.5, 1.6));
  EXPECT_FALSE(validWith({2, 0}, 0.5, 0.2, 3.5, 1.6));
  EXPECT_FALSE(validWith({2, 1}, 0.5, 0.2, 3.5, 1.6));
}

TEST(GridMotionValidator, ThroughACornerNeedsBothSideCells)
{
  // From (0.5, 0.5) to (3.5, 1.5) the segment passes exactly through the corner (2, 1): the step (1,0) -> (2,1) is
  // diagonal and cuts the corner of (2,0) or (1,1) when either is a building.
  EXPECT_FALSE(validWith({2, 0}, 0.5, 0.5, 3.5, 1.5));
  EXPECT_FALSE(validWith({1, 1}, 0.5, 0.5, 3.5, 1.5));
  EXPECT_TRUE(validWith({4, 2}, 0.5, 0.5, 3.5, 1.5));
}
