// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <memory>

#include <ompl/base/ScopedState.h>

#include "active_jammer_localization/planning/feasible_cell_state_sampler.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(GridStateSpace, MapsStatesToCellsAndFIndices)
{
  auto g = ajl_test::makeOpenGrid(6, 4, 2.0);
  g.obstacle[g.geometry.linear(world::Cell{2, 1})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  auto graph = std::make_shared<const GridGraph>(g.feasible);
  auto space = std::make_shared<GridStateSpace>(graph);
  // Bounds are the grid extent in the map frame (origin 0, 6 x 4 cells of 2 m).
  EXPECT_DOUBLE_EQ(space->getBounds().low[0], 0.0);
  EXPECT_DOUBLE_EQ(space->getBounds().high[0], 12.0);
  EXPECT_DOUBLE_EQ(space->getBounds().high[1], 8.0);
  ob::ScopedState<> s(space);
  for (int k = 0; k < static_cast<int>(g.feasible.size()); ++k)
  {
    space->setIndex(s.get(), k);
    EXPECT_EQ(space->indexOf(s.get()), k);
    EXPECT_EQ(space->cellOf(s.get()), g.feasible.cell(k));
  }
  space->setCell(s.get(), world::Cell{2, 1});  // an obstacle: a cell, but no F index
  EXPECT_EQ(space->cellOf(s.get()), (world::Cell{2, 1}));
  EXPECT_EQ(space->indexOf(s.get()), -1);
  s[0] = -0.5;  // off the grid
  EXPECT_EQ(space->indexOf(s.get()), -1);
  // Any point of a cell stands for it, not only its centre.
  s[0] = 0.01;
  s[1] = 1.99;
  EXPECT_EQ(space->cellOf(s.get()), (world::Cell{0, 0}));
}

TEST(GridStateSpace, DefaultSamplerDrawsFeasibleCells)
{
  auto graph = std::make_shared<const GridGraph>(ajl_test::makeOpenGrid(3, 3).feasible);
  auto space = std::make_shared<GridStateSpace>(graph);
  EXPECT_NE(dynamic_cast<FeasibleCellStateSampler*>(space->allocDefaultStateSampler().get()), nullptr);
  EXPECT_NE(dynamic_cast<FeasibleCellStateSampler*>(space->allocStateSampler().get()), nullptr);
}

TEST(GridStateSpace, RejectsEmptyGraphs)
{
  EXPECT_THROW(GridStateSpace(nullptr), std::invalid_argument);
  auto g = ajl_test::makeOpenGrid(2, 2);
  g.obstacle.assign(g.obstacle.size(), 1);
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  EXPECT_THROW(GridStateSpace(std::make_shared<const GridGraph>(g.feasible)), std::invalid_argument);
  auto plain = std::make_shared<ob::RealVectorStateSpace>(2);
  plain->setBounds(0.0, 1.0);
  const auto si = std::make_shared<ob::SpaceInformation>(plain);
  EXPECT_EQ(gridSpaceOf(si), nullptr);
  EXPECT_THROW(requireGridSpace(si, "test"), std::invalid_argument);
}
