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
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "active_jammer_localization/planning/path_budget.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
using ajl_test::RandomGrid;
namespace world = active_jammer_localization::world;

namespace
{
/** One solve() of a fresh AucbStarPlanner on its own problem definition, as F indices. */
struct Solved
{
  ob::PlannerStatus status;
  IndexPath path;
  double cost = 0.0;
  std::size_t expansions = 0;
};

Solved solveCells(const RandomGrid& g, const Eigen::VectorXd& acquisition, double lambda_len, double lambda_info,
                  int start, int goal, int connectivity = 8)
{
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  const GridStateSpace* space = gridSpaceOf(si);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si->getStateSpace()), t(si->getStateSpace());
  space->setIndex(s.get(), start);
  space->setIndex(t.get(), goal);
  pdef->setStartAndGoalStates(s, t);
  auto objective = std::make_shared<AcquisitionCostObjective>(si, acquisition, lambda_len, lambda_info);
  pdef->setOptimizationObjective(objective);
  AucbStarPlanner planner(si);
  planner.setConnectivity(connectivity);
  planner.setProblemDefinition(pdef);
  Solved out;
  out.status = planner.solve(ob::plannerNonTerminatingCondition());
  out.expansions = planner.search().expanded().size();
  if (const ob::PathPtr p = pdef->getSolutionPath())
  {
    for (const ob::State* st : p->as<og::PathGeometric>()->getStates())
      out.path.push_back(space->indexOf(st));
    out.cost = p->cost(objective).value();
  }
  return out;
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
    std::uniform_int_distribution<int> cell(0, static_cast<int>(g.feasible.size()) - 1);
    const int start = cell(rng);
    int goal = cell(rng);
    if (goal == start)
      goal = (start + 1) % static_cast<int>(g.feasible.size());
    const std::vector<double> ref = ajl_test::bruteForceDijkstra(g, start, lambda_len, lambda_info, connectivity);
    const Solved plan = solveCells(g, g.acquisition, lambda_len, lambda_info, start, goal, connectivity);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), start);
    // F is one connected region (in both connectivities): every goal is reachable.
    ASSERT_FALSE(std::isinf(ref[goal]));
    EXPECT_EQ(plan.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(plan.path.back(), goal);
    ++cases;
    EXPECT_NEAR(plan.cost, ref[goal], 1e-9 * (1.0 + ref[goal]));
    EXPECT_NEAR(pathCost(g, plan.path, lambda_len, lambda_info, connectivity), plan.cost, 1e-9 * (1.0 + plan.cost));
  }
  EXPECT_GE(cases, 300);
}

TEST_F(AucbStarPlannerTest, LambdaInfoZeroGivesShortestPath)
{
  // Open grid: the shortest 8-connected path is the octile distance.
  const RandomGrid open = ajl_test::makeOpenGrid(30, 20, 2.0);
  const int start = open.feasible.indexOf(world::Cell{2, 3});
  const int goal = open.feasible.indexOf(world::Cell{27, 15});
  Eigen::VectorXd wild = Eigen::VectorXd::LinSpaced(open.feasible.size(), -5.0, 9.0);
  const Solved plan = solveCells(open, wild, 1.0, 0.0, start, goal);
  const double octile = 2.0 * (25 - 12 + 12 * std::sqrt(2.0));
  EXPECT_NEAR(pathLengthMetres(GridGraph(open.feasible), plan.path), octile, 1e-9);
  EXPECT_NEAR(plan.cost, octile, 1e-9);

  // Random obstacles: the length equals the brute-force shortest path (lambda_len = 1, lambda_info = 0).
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    const RandomGrid g = ajl_test::makeRandomGrid(rng, 25, 25, 0.3);
    if (g.feasible.size() < 2)
      continue;
    const int s = 0;
    const int t = static_cast<int>(g.feasible.size()) - 1;
    const Solved pl = solveCells(g, g.acquisition, 1.0, 0.0, s, t);
    const std::vector<double> ref = ajl_test::bruteForceDijkstra(g, s, 1.0, 0.0);
    EXPECT_NEAR(pathLengthMetres(GridGraph(g.feasible), pl.path), ref[t], 1e-9 * (1.0 + ref[t]));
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
  const GridGraph graph(g.feasible);
  const Solved straight = solveCells(g, acq, 1.0, 0.0, start, goal);
  const Solved informed = solveCells(g, acq, 1.0, 0.9, start, goal);
  EXPECT_DOUBLE_EQ(meanAcq(straight.path), 0.0);
  EXPECT_GT(meanAcq(informed.path), 0.4);
  // The detour is longer but cheaper under the objective.
  EXPECT_GT(pathLengthMetres(graph, informed.path), pathLengthMetres(graph, straight.path));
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

  // Same path and cost as a planner used without SimpleSetup, and as the brute-force reference.
  const Solved plan = solveCells(g, g.acquisition, 1.0, 0.6, s, t);
  ASSERT_EQ(path.getStateCount(), plan.path.size());
  for (std::size_t q = 0; q < plan.path.size(); ++q)
    EXPECT_EQ(space->indexOf(path.getState(q)), plan.path[q]);
  const double ref = ajl_test::bruteForceDijkstra(g, s, 1.0, 0.6)[t];
  EXPECT_NEAR(path.cost(objective).value(), ref, 1e-9 * ref);
  EXPECT_NEAR(path.cost(objective).value(), plan.cost, 1e-9 * ref);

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

TEST_F(AucbStarPlannerTest, NewProblemDefinitionTakesItsObjective)
{
  // One planner instance, two problems with different objectives: the second solve() must not reuse the first one's.
  const RandomGrid g = ajl_test::makeOpenGrid(21, 11, 2.0);
  Eigen::VectorXd acq = Eigen::VectorXd::Zero(g.feasible.size());
  for (int i = 0; i < 21; ++i)
    acq[g.feasible.indexOf(world::Cell{i, 9})] = 1.0;
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(g.feasible);
  AucbStarPlanner planner(si);
  ob::ScopedState<> s(si->getStateSpace()), t(si->getStateSpace());
  gridSpaceOf(si)->setCell(s.get(), world::Cell{0, 5});
  gridSpaceOf(si)->setCell(t.get(), world::Cell{20, 5});
  std::vector<std::size_t> lengths;
  for (double lambda_info : {0.0, 0.9, 0.0})
  {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, t);
    pdef->setOptimizationObjective(std::make_shared<AcquisitionCostObjective>(si, acq, 1.0, lambda_info));
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.getProblemDefinition()->getOptimizationObjective(), pdef->getOptimizationObjective());
    lengths.push_back(pdef->getSolutionPath()->as<og::PathGeometric>()->getStateCount());
  }
  EXPECT_EQ(lengths[0], 21u);  // straight along row 5
  EXPECT_GT(lengths[1], lengths[0]);  // the detour through row 9
  EXPECT_EQ(lengths[2], lengths[0]);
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
