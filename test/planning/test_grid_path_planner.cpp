// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/aucb_star_planner.h"
#include "active_jammer_localization/planning/cell_path.h"
#include "active_jammer_localization/planning/grid_path_planner.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "active_jammer_localization/planning/planner_factory.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

namespace
{
class GridPathPlannerTest : public ::testing::Test
{
protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

/** A 24 x 16 grid of 2 m cells with a wall at i = 11, j = 0..11: the way from left to right goes over its top. */
ajl_test::RandomGrid walledGrid()
{
  auto g = ajl_test::makeOpenGrid(24, 16);
  for (int j = 0; j < 12; ++j)
    g.obstacle[g.geometry.linear(world::Cell{11, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  g.acquisition.resize(static_cast<Eigen::Index>(g.feasible.size()));
  for (Eigen::Index k = 0; k < g.acquisition.size(); ++k)
    g.acquisition[k] = u(rng);
  return g;
}
}  // namespace

TEST_F(GridPathPlannerTest, AucbStarGivesTheOptimalPathOfADirectSolve)
{
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial)
  {
    const auto g = ajl_test::makeRandomGrid(rng, 25, 20, 0.3);
    if (g.feasible.size() < 2)
      continue;
    GridPlannerParams params;
    params.lambda_len = 1.2;
    params.lambda_info = 0.7;
    params.connectivity = trial % 2 == 0 ? 8 : 4;
    GridPathPlanner planner(std::make_shared<const GridGraph>(g.feasible), params);
    EXPECT_TRUE(planner.exact());
    std::uniform_int_distribution<int> cell(0, static_cast<int>(g.feasible.size()) - 1);
    const int s = cell(rng);
    const int t = (s + 1 + cell(rng)) % static_cast<int>(g.feasible.size());
    const GridPlan plan = planner.plan(s, t, g.acquisition);
    ASSERT_TRUE(plan.exact);
    EXPECT_EQ(plan.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(plan.path.front(), s);
    EXPECT_EQ(plan.path.back(), t);
    EXPECT_TRUE(isCellPath(*planner.graph(), plan.path));
    EXPECT_GT(plan.expansions, 0u);
    const double ref = ajl_test::bruteForceDijkstra(g, s, 1.2, 0.7, params.connectivity)[t];
    EXPECT_NEAR(plan.cost, ref, 1e-9 * (1.0 + ref));

    // The same problem on a planner used without the wrapper: identical cells.
    const auto si = makeGridSpaceInformation(g.feasible);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    gridSpaceOf(si)->setIndex(a.get(), s);
    gridSpaceOf(si)->setIndex(b.get(), t);
    pdef->setStartAndGoalStates(a, b);
    pdef->setOptimizationObjective(std::make_shared<AcquisitionCostObjective>(si, g.acquisition, 1.2, 0.7));
    AucbStarPlanner direct(si);
    direct.setConnectivity(params.connectivity);
    direct.setProblemDefinition(pdef);
    ASSERT_EQ(direct.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    IndexPath cells;
    for (const ob::State* st : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
      cells.push_back(gridSpaceOf(si)->indexOf(st));
    EXPECT_EQ(plan.path, cells);
  }
}

TEST_F(GridPathPlannerTest, ReusedAucbStarPlannerFollowsEachNewMap)
{
  const auto g = walledGrid();
  auto graph = std::make_shared<const GridGraph>(g.feasible);
  GridPathPlanner reused(graph, GridPlannerParams());
  std::mt19937 rng(3);
  const int s = g.feasible.indexOf(world::Cell{2, 2});
  const int t = g.feasible.indexOf(world::Cell{21, 3});
  for (int trial = 0; trial < 5; ++trial)
  {
    Eigen::VectorXd acq = g.acquisition;
    std::shuffle(acq.data(), acq.data() + acq.size(), rng);
    GridPathPlanner fresh(graph, GridPlannerParams());
    const GridPlan a = reused.plan(s, t, acq);
    const GridPlan b = fresh.plan(s, t, acq);
    EXPECT_EQ(a.path, b.path);
    EXPECT_DOUBLE_EQ(a.cost, b.cost);
  }
}

namespace
{
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AJL_TEST_LEAK_CHECKED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define AJL_TEST_LEAK_CHECKED 1
#endif
#ifdef AJL_TEST_LEAK_CHECKED
constexpr bool kLeakChecked = true;
#else
constexpr bool kLeakChecked = false;
#endif

/** OMPL 1.6 (Debian 12) planners that leak states their solve() clones (LeakSanitizer, one run each; upstream
 *  ompl/ompl#833 for LazyPRM): not our leaks, so the AddressSanitizer build does not run them (docs/PLANNING.md). */
bool leaksStatesInOmpl(const std::string& name)
{
  return name == "LazyPRM" || name == "LazyPRMstar" || name == "SORRTstar" || name == "SST";
}
}  // namespace

TEST_F(GridPathPlannerTest, SamplingPlannersGiveValidCellPaths)
{
  // The named ones must reach the goal on this easy map; every other planner must at least give a valid path.
  const auto g = walledGrid();
  auto graph = std::make_shared<const GridGraph>(g.feasible);
  const int s = g.feasible.indexOf(world::Cell{2, 2});
  const int t = g.feasible.indexOf(world::Cell{21, 3});
  for (const std::string& name : geometricPlannerNames())
  {
    if (name == kAucbStarName)
      continue;
    if (kLeakChecked && leaksStatesInOmpl(name))
      continue;
    SCOPED_TRACE(name);
    const bool named = name == "RRTstar" || name == "PRMstar" || name == "LazyPRMstar" || name == "BITstar";
    GridPlannerParams params;
    params.planner = name;
    params.time_limit_s = named ? 1.0 : 0.2;
    GridPathPlanner planner(graph, params);
    EXPECT_FALSE(planner.exact());
    const GridPlan plan = planner.plan(s, t, g.acquisition);
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), s);
    EXPECT_TRUE(isCellPath(*graph, plan.path));
    if (named)
    {
      EXPECT_TRUE(plan.exact) << plan.status.asString();
      EXPECT_EQ(plan.path.back(), t);
      EXPECT_GT(plan.cost, 0.0);
    }
    if (plan.exact)
    {
      EXPECT_EQ(plan.path.back(), t);
    }
    // A second plan on the same wrapper gets a fresh planner (and still works).
    const GridPlan again = planner.plan(t, s, g.acquisition);
    EXPECT_EQ(again.path.front(), t);
    EXPECT_TRUE(isCellPath(*graph, again.path));
  }
}

TEST_F(GridPathPlannerTest, DegenerateRequestsAndBadSettings)
{
  const auto g = walledGrid();
  auto graph = std::make_shared<const GridGraph>(g.feasible);
  GridPathPlanner planner(graph, GridPlannerParams());
  const GridPlan same = planner.plan(5, 5, g.acquisition);
  EXPECT_TRUE(same.exact);
  EXPECT_EQ(same.path, IndexPath{5});
  EXPECT_THROW(planner.plan(-1, 5, g.acquisition), std::invalid_argument);
  EXPECT_THROW(planner.plan(0, static_cast<int>(g.feasible.size()), g.acquisition), std::invalid_argument);
  EXPECT_THROW(planner.plan(0, 5, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd bad = g.acquisition;
  bad[2] = std::nan("");
  EXPECT_THROW(planner.plan(0, 5, bad), std::invalid_argument);

  GridPlannerParams p;
  p.planner = "RRT*";
  EXPECT_THROW(GridPathPlanner(graph, p), std::invalid_argument);
  p = GridPlannerParams();
  p.lambda_info = p.lambda_len;  // zero-cost edges would break A*
  EXPECT_THROW(GridPathPlanner(graph, p), std::invalid_argument);
  p = GridPlannerParams();
  p.connectivity = 6;
  EXPECT_THROW(GridPathPlanner(graph, p), std::invalid_argument);
  p = GridPlannerParams();
  p.time_limit_s = 0.0;
  EXPECT_THROW(GridPathPlanner(graph, p), std::invalid_argument);
}
