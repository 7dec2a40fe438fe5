// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/aucb_star_planner.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
using ajl_test::RandomGrid;
namespace world = active_jammer_localization::world;

namespace
{
AucbStarPlannerPtr makePlanner(const RandomGrid& g, double lambda_len, double lambda_info, int connectivity = 8)
{
  auto planner = std::make_shared<AucbStarPlanner>(makeGridSpaceInformation(g.feasible));
  planner->setLambdaLen(lambda_len);
  planner->setLambdaInfo(lambda_info);
  planner->setConnectivity(connectivity);
  return planner;
}

/** Edge costs recomputed independently along a path; also asserts each step is legal. */
double pathCost(const RandomGrid& g, const IndexPath& path, double lambda_len, double lambda_info, int connectivity)
{
  const Eigen::VectorXd a = ajl_test::normalise(g.acquisition);
  double cost = 0.0;
  for (std::size_t s = 1; s < path.size(); ++s)
  {
    const world::Cell c0 = g.feasible.cell(path[s - 1]);
    const world::Cell c1 = g.feasible.cell(path[s]);
    const int di = c1.i - c0.i;
    const int dj = c1.j - c0.j;
    EXPECT_LE(std::abs(di), 1);
    EXPECT_LE(std::abs(dj), 1);
    EXPECT_FALSE(di == 0 && dj == 0);
    if (connectivity == 4)
    {
      EXPECT_EQ(std::abs(di) + std::abs(dj), 1);
    }
    // Never into an obstacle, never across an obstacle corner.
    EXPECT_TRUE(world::stepAllowed(g.geometry, g.obstacle, c0, c1));
    const double len = std::sqrt(double(di * di + dj * dj)) * g.geometry.resolution;
    cost += (lambda_len - lambda_info * 0.5 * (a[path[s - 1]] + a[path[s]])) * len;
  }
  return cost;
}

class QuietOmpl : public ::testing::Test
{
protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};
using AucbStarPlannerTest = QuietOmpl;
}  // namespace

TEST_F(AucbStarPlannerTest, MatchesBruteForceDijkstraOnRandomGrids)
{
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> size(4, 28);
  std::uniform_real_distribution<double> density(0.0, 0.45);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int cases = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const double res = trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 2.0 : 0.5);
    const RandomGrid g = ajl_test::makeRandomGrid(rng, size(rng), size(rng), density(rng), res);
    if (g.feasible.size() < 2)
      continue;
    const double lambda_len = 0.5 + 2.5 * u01(rng);
    const double lambda_info = (trial % 5 == 0 ? 0.0 : 0.99 * u01(rng)) * lambda_len;
    const int connectivity = trial % 4 == 3 ? 4 : 8;
    auto planner = makePlanner(g, lambda_len, lambda_info, connectivity);
    std::uniform_int_distribution<int> cell(0, static_cast<int>(g.feasible.size()) - 1);
    const int start = cell(rng);
    int goal = cell(rng);
    if (goal == start)
      goal = (start + 1) % static_cast<int>(g.feasible.size());
    const std::vector<double> ref = ajl_test::bruteForceDijkstra(g, start, lambda_len, lambda_info, connectivity);
    const CellPlan plan = planner->planCells(start, goal, g.acquisition);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), start);
    if (std::isinf(ref[goal]))
    {
      ADD_FAILURE() << "F is connected: every goal must be reachable";
    }
    else
    {
      EXPECT_EQ(plan.status, PlanStatus::kOk) << plan.message;
      EXPECT_EQ(plan.goal, goal);
      ++cases;
    }
    EXPECT_EQ(plan.path.back(), plan.goal);
    EXPECT_NEAR(plan.cost, ref[plan.goal], 1e-9 * (1.0 + ref[plan.goal]));
    EXPECT_NEAR(pathCost(g, plan.path, lambda_len, lambda_info, connectivity), plan.cost, 1e-9 * (1.0 + plan.cost));
  }
  EXPECT_GE(cases, 300);
}

TEST_F(AucbStarPlannerTest, LambdaInfoZeroGivesShortestPath)
{
  // Open grid: the shortest 8-connected path is the octile distance.
  const RandomGrid open = ajl_test::makeOpenGrid(30, 20, 2.0);
  auto planner = makePlanner(open, 1.0, 0.0);
  const int start = open.feasible.indexOf(world::Cell{2, 3});
  const int goal = open.feasible.indexOf(world::Cell{27, 15});
  Eigen::VectorXd wild = Eigen::VectorXd::LinSpaced(open.feasible.size(), -5.0, 9.0);
  const CellPlan plan = planner->planCells(start, goal, wild);
  const double octile = 2.0 * (25 - 12 + 12 * std::sqrt(2.0));
  EXPECT_NEAR(plan.length_m, octile, 1e-9);
  EXPECT_NEAR(plan.cost, octile, 1e-9);

  // Random obstacles: the length equals the brute-force shortest path (lambda_len = 1, lambda_info = 0).
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    const RandomGrid g = ajl_test::makeRandomGrid(rng, 25, 25, 0.3);
    if (g.feasible.size() < 2)
      continue;
    auto p = makePlanner(g, 1.0, 0.0);
    const int s = 0;
    const int t = static_cast<int>(g.feasible.size()) - 1;
    const CellPlan pl = p->planCells(s, t, g.acquisition);
    const std::vector<double> ref = ajl_test::bruteForceDijkstra(g, s, 1.0, 0.0);
    EXPECT_NEAR(pl.length_m, ref[t], 1e-9 * (1.0 + ref[t]));
  }
}

TEST_F(AucbStarPlannerTest, RaisingLambdaInfoRoutesThroughHighAcquisition)
{
  // Start and goal on row 5; a high-acquisition corridor on row 9, zero elsewhere.
  const RandomGrid g = ajl_test::makeOpenGrid(21, 11, 2.0);
  Eigen::VectorXd acq = Eigen::VectorXd::Zero(g.feasible.size());
  for (int i = 0; i < 21; ++i)
    acq[g.feasible.indexOf(world::Cell{i, 9})] = 1.0;
  const int start = g.feasible.indexOf(world::Cell{0, 5});
  const int goal = g.feasible.indexOf(world::Cell{20, 5});
  auto meanAcq = [&](const IndexPath& p) {
    double s = 0.0;
    for (int k : p)
      s += acq[k];
    return s / p.size();
  };
  auto planner = makePlanner(g, 1.0, 0.0);
  const CellPlan straight = planner->planCells(start, goal, acq);
  planner->setLambdaInfo(0.9);
  const CellPlan informed = planner->planCells(start, goal, acq);
  EXPECT_DOUBLE_EQ(meanAcq(straight.path), 0.0);
  EXPECT_GT(meanAcq(informed.path), 0.4);
  EXPECT_GT(informed.length_m, straight.length_m);  // the detour is longer but cheaper under the objective
  EXPECT_EQ(informed.path.back(), goal);
}

TEST_F(AucbStarPlannerTest, WorksThroughSimpleSetup)
{
  std::mt19937 rng(11);
  const RandomGrid g = ajl_test::makeRandomGrid(rng, 40, 30, 0.25);
  ASSERT_GT(g.feasible.size(), 100u);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  const int s = 3;
  const int t = static_cast<int>(g.feasible.size()) - 5;
  space->setIndex(start.get(), s);
  space->setIndex(goal.get(), t);
  ss.setStartAndGoalStates(start, goal);
  auto objective = std::make_shared<AcquisitionCostObjective>(si, g.acquisition, 1.0, 0.6);
  ss.setOptimizationObjective(objective);
  auto planner = std::make_shared<AucbStarPlanner>(si);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_TRUE(ss.haveExactSolutionPath());
  og::PathGeometric& path = ss.getSolutionPath();
  EXPECT_TRUE(path.check());

  // Same path and cost as the direct API and as the brute-force reference.
  auto direct = makePlanner(g, 1.0, 0.6);
  const CellPlan plan = direct->planCells(s, t, g.acquisition);
  ASSERT_EQ(path.getStateCount(), plan.path.size());
  for (std::size_t q = 0; q < plan.path.size(); ++q)
    EXPECT_EQ(space->indexOf(path.getState(q)), plan.path[q]);
  const double ref = ajl_test::bruteForceDijkstra(g, s, 1.0, 0.6)[t];
  EXPECT_NEAR(path.cost(objective).value(), ref, 1e-9 * ref);
  EXPECT_NEAR(ss.getProblemDefinition()->getSolutionPath() ? path.cost(objective).value() : 0.0, plan.cost,
              1e-9 * ref);

  ob::PlannerData data(si);
  ss.getPlannerData(data);
  EXPECT_GT(data.numVertices(), plan.path.size());
  EXPECT_EQ(data.numStartVertices(), 1u);
}

TEST_F(AucbStarPlannerTest, ClearAndResolveGivesSamePath)
{
  std::mt19937 rng(5);
  const RandomGrid g = ajl_test::makeRandomGrid(rng, 30, 30, 0.3);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  gridSpaceOf(si)->setIndex(start.get(), 0);
  gridSpaceOf(si)->setIndex(goal.get(), static_cast<int>(g.feasible.size()) - 1);
  ss.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<AucbStarPlanner>(si);
  planner->setAcquisition(g.acquisition);  // no objective given: the planner builds its own from the map
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_NE(dynamic_cast<const AcquisitionCostObjective*>(ss.getOptimizationObjective().get()), nullptr);
  std::vector<int> first;
  for (auto* st : ss.getSolutionPath().getStates())
    first.push_back(gridSpaceOf(si)->indexOf(st));
  ss.clear();
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  std::vector<int> second;
  for (auto* st : ss.getSolutionPath().getStates())
    second.push_back(gridSpaceOf(si)->indexOf(st));
  EXPECT_EQ(first, second);
}

TEST_F(AucbStarPlannerTest, ParamsRoundTrip)
{
  const RandomGrid g = ajl_test::makeOpenGrid(5, 5);
  AucbStarPlanner planner(makeGridSpaceInformation(g.feasible));
  for (const char* name : {"lambda_len", "lambda_info", "budget_steps", "connectivity"})
    EXPECT_TRUE(planner.params().hasParam(name)) << name;
  ASSERT_TRUE(planner.params().setParam("lambda_info", "0.5"));
  EXPECT_DOUBLE_EQ(planner.getLambdaInfo(), 0.5);
  std::string value;
  ASSERT_TRUE(planner.params().getParam("lambda_info", value));
  EXPECT_DOUBLE_EQ(std::stod(value), 0.5);
  ASSERT_TRUE(planner.params().setParam("lambda_len", "2.25"));
  EXPECT_DOUBLE_EQ(planner.getLambdaLen(), 2.25);
  ASSERT_TRUE(planner.params().setParam("connectivity", "4"));
  EXPECT_EQ(planner.getConnectivity(), 4);
  ASSERT_TRUE(planner.params().setParam("budget_steps", "50"));
  EXPECT_DOUBLE_EQ(planner.getBudgetSteps(), 50.0);
  planner.setBudgetSteps(kInfiniteBudget);
  ASSERT_TRUE(planner.params().getParam("budget_steps", value));
  EXPECT_TRUE(std::isinf(std::stod(value)));
  EXPECT_EQ(planner.params().getParams().at("lambda_info")->getRangeSuggestion(), "0.:0.01:100.");
  EXPECT_THROW(planner.setConnectivity(6), std::invalid_argument);
  EXPECT_THROW(planner.setLambdaInfo(-1.0), std::invalid_argument);
  EXPECT_THROW(planner.setBudgetSteps(0.0), std::invalid_argument);
  const auto& specs = planner.getSpecs();
  EXPECT_TRUE(specs.optimizingPaths);
  EXPECT_TRUE(specs.approximateSolutions);
}

TEST_F(AucbStarPlannerTest, BudgetStepsGivesApproximateCutPath)
{
  const RandomGrid g = ajl_test::makeOpenGrid(40, 5);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  gridSpaceOf(si)->setIndex(start.get(), g.feasible.indexOf(world::Cell{0, 2}));
  gridSpaceOf(si)->setIndex(goal.get(), g.feasible.indexOf(world::Cell{39, 2}));
  ss.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<AucbStarPlanner>(si);
  planner->setBudgetSteps(10);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(ss.getSolutionPath().getStateCount(), 11u);
  EXPECT_NEAR(ss.getProblemDefinition()->getSolutionDifference(), 29 * 2.0, 1e-9);
}

TEST_F(AucbStarPlannerTest, PathLengthObjectiveGoesThroughOpt)
{
  // Without objective and acquisition the planner falls back to path length, evaluated through opt_.
  std::mt19937 rng(99);
  const RandomGrid g = ajl_test::makeRandomGrid(rng, 20, 20, 0.3);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  const int t = static_cast<int>(g.feasible.size()) - 1;
  gridSpaceOf(si)->setIndex(start.get(), 0);
  gridSpaceOf(si)->setIndex(goal.get(), t);
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<AucbStarPlanner>(si));
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(dynamic_cast<const ob::PathLengthOptimizationObjective*>(ss.getOptimizationObjective().get()), nullptr);
  const double ref = ajl_test::bruteForceDijkstra(g, 0, 1.0, 0.0)[t];
  EXPECT_NEAR(ss.getSolutionPath().length(), ref, 1e-9 * ref);
}

TEST_F(AucbStarPlannerTest, DegenerateRequestsAreHandled)
{
  // Note: without corner cutting every diagonal step has a two-step orthogonal detour, so F is 4-connected as well
  // and kTargetUnreachable cannot be produced from a FeasibleSet; the other degenerate cases are checked here.
  RandomGrid g = ajl_test::makeOpenGrid(5, 5);
  g.obstacle[g.geometry.linear(world::Cell{2, 3})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  g.acquisition = Eigen::VectorXd::LinSpaced(g.feasible.size(), 0.0, 1.0);
  auto planner = makePlanner(g, 1.0, 0.5, 4);
  const int start = g.feasible.indexOf(world::Cell{0, 0});
  const int far = g.feasible.indexOf(world::Cell{4, 4});

  CellPlan p = planner->planCells(start, start, g.acquisition);
  EXPECT_EQ(p.status, PlanStatus::kTargetIsStart);
  EXPECT_FALSE(p.message.empty());
  EXPECT_EQ(p.path, IndexPath{start});

  const world::Cell wall{2, 3};
  p = planner->planCells(start, -1, g.acquisition, &wall);
  EXPECT_EQ(p.status, PlanStatus::kTargetOutsideF);
  const world::Cell snapped = g.feasible.cell(p.goal);
  EXPECT_EQ(std::abs(snapped.i - 2) + std::abs(snapped.j - 3), 1);
  EXPECT_EQ(p.path.back(), p.goal);

  p = planner->planCells(start, 1000, g.acquisition);  // no cell given: the acquisition argmax
  EXPECT_EQ(p.status, PlanStatus::kTargetOutsideF);
  EXPECT_EQ(p.goal, static_cast<int>(g.feasible.size()) - 1);

  p = planner->planCells(-3, far, g.acquisition);
  EXPECT_EQ(p.status, PlanStatus::kStartInvalid);
  EXPECT_TRUE(p.path.empty());

  EXPECT_THROW(planner->planCells(start, far, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd bad = g.acquisition;
  bad[1] = std::nan("");
  EXPECT_THROW(planner->planCells(start, far, bad), std::invalid_argument);
  planner->setLambdaInfo(1.0);  // == lambda_len: zero-cost edges would break A*
  EXPECT_THROW(planner->planCells(start, far, g.acquisition), std::invalid_argument);
}

TEST_F(AucbStarPlannerTest, RespectsTheTerminationCondition)
{
  // A weak heuristic (lambda_info close to lambda_len) forces far more than 1024 expansions before the goal.
  std::mt19937 rng(3);
  RandomGrid g = ajl_test::makeOpenGrid(200, 200);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Eigen::Index k = 0; k < g.acquisition.size(); ++k)
    g.acquisition[k] = u(rng);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  gridSpaceOf(si)->setIndex(start.get(), g.feasible.indexOf(world::Cell{0, 0}));
  gridSpaceOf(si)->setIndex(goal.get(), g.feasible.indexOf(world::Cell{199, 199}));
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<AcquisitionCostObjective>(si, g.acquisition, 1.0, 0.95));
  AucbStarPlanner planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ob::PlannerStatus st = planner.solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_NE(st, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LT(planner.search().expanded().size(), 2048u);
  // Without the stop it finishes with the exact optimum.
  pdef->clearSolutionPaths();
  EXPECT_EQ(planner.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(AucbStarPlannerTest, SeveralGoalStatesGiveTheCheapestOne)
{
  std::mt19937 rng(31);
  const RandomGrid g = ajl_test::makeRandomGrid(rng, 30, 30, 0.25);
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si->getStateSpace()), s(si->getStateSpace());
  gridSpaceOf(si)->setIndex(start.get(), 0);
  pdef->addStartState(start);
  auto goals = std::make_shared<ob::GoalStates>(si);
  const int n = static_cast<int>(g.feasible.size());
  const std::vector<int> targets{n - 1, n / 2, n / 3};
  for (int k : targets)
  {
    gridSpaceOf(si)->setIndex(s.get(), k);
    goals->addState(s);
  }
  pdef->setGoal(goals);
  auto objective = std::make_shared<AcquisitionCostObjective>(si, g.acquisition, 1.0, 0.7);
  pdef->setOptimizationObjective(objective);
  AucbStarPlanner planner(si);
  planner.setProblemDefinition(pdef);
  ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(1.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const std::vector<double> ref = ajl_test::bruteForceDijkstra(g, 0, 1.0, 0.7);
  double best = std::numeric_limits<double>::infinity();
  for (int k : targets)
    best = std::min(best, ref[k]);
  EXPECT_NEAR(pdef->getSolutionPath()->cost(objective).value(), best, 1e-9 * best);
}

TEST_F(AucbStarPlannerTest, RejectsNonGridSpace)
{
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_THROW(AucbStarPlanner planner(si), std::invalid_argument);
}
