// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "active_jammer_localization/planning/feasible_cell_validity_checker.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(FeasibleCellValidityChecker, ValidityIsMembershipOfF)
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
  FeasibleCellValidityChecker checker(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (int j = -1; j <= 9; ++j)
    for (int i = -1; i <= 9; ++i)
    {
      space->setCell(s.get(), world::Cell{i, j});
      EXPECT_EQ(checker.isValid(s.get()), g.feasible.contains(world::Cell{i, j})) << i << ", " << j;
    }
  space->setCell(s.get(), world::Cell{6, 6});  // courtyard: free, but not reachable, so not in F
  EXPECT_FALSE(checker.isValid(s.get()));
  EXPECT_FALSE(si->isValid(s.get()));
  auto plain = std::make_shared<ob::RealVectorStateSpace>(2);
  plain->setBounds(0.0, 1.0);
  EXPECT_THROW(FeasibleCellValidityChecker(std::make_shared<ob::SpaceInformation>(plain)), std::invalid_argument);
}
