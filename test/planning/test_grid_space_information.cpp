// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/feasible_cell_validity_checker.h"
#include "active_jammer_localization/planning/grid_motion_validator.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(GridSpaceInformation, IsSetUpWithTheGridCheckers)
{
  const auto g = ajl_test::makeOpenGrid(5, 4);
  const auto si = makeGridSpaceInformation(g.feasible);
  EXPECT_TRUE(si->isSetup());
  ASSERT_NE(gridSpaceOf(si), nullptr);
  EXPECT_EQ(gridSpaceOf(si)->graph()->size(), g.feasible.size());
  EXPECT_NE(dynamic_cast<const FeasibleCellValidityChecker*>(si->getStateValidityChecker().get()), nullptr);
  EXPECT_NE(dynamic_cast<const GridMotionValidator*>(si->getMotionValidator().get()), nullptr);
  EXPECT_THROW(makeGridSpaceInformation(GridGraphConstPtr()), std::invalid_argument);
}

TEST(GridSpaceInformation, RrtStarRunsOnTheSameSpaceAndObjective)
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
  for (const ob::State* st : ss.getSolutionPath().getStates())
    EXPECT_TRUE(si->isValid(st));
}
