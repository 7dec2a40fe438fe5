// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "active_jammer_localization/planning/aucb_strategy.h"
#include "active_jammer_localization/planning/cell_path.h"
#include "active_jammer_localization/planning/path_budget.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(AucbStrategy, CutsAtDeltaAndMeasuresAtUniformWaypoints)
{
  std::mt19937 rng(42);
  const auto g = ajl_test::makeRandomGrid(rng, 60, 60, 0.25);
  StrategyParams p;
  p.budget_steps = 20;
  p.measurements = 2;
  AucbStrategy limited(p);
  AucbStrategy unlimited(p, true);
  GridPathPlanner reference(std::make_shared<const GridGraph>(g.feasible), GridPlannerParams());
  int cut_cases = 0;
  for (int trial = 0; trial < 30; ++trial)
  {
    std::uniform_int_distribution<int> cell(0, static_cast<int>(g.feasible.size()) - 1);
    const int agent = cell(rng);
    Eigen::VectorXd acq = g.acquisition;
    std::shuffle(acq.data(), acq.data() + acq.size(), rng);
    Eigen::Index argmax;
    acq.maxCoeff(&argmax);
    if (argmax == agent)
      continue;
    const StrategyResult r = limited.next(g.feasible, agent, acq, rng);
    const StrategyResult full = unlimited.next(g.feasible, agent, acq, rng);
    const GridPlan plan = reference.plan(agent, static_cast<int>(argmax), acq);
    EXPECT_EQ(r.status, PlanStatus::kOk) << r.message;
    // aucb_inf walks the whole optimal path to x_c = argmax.
    EXPECT_EQ(full.path, plan.path);
    EXPECT_EQ(full.agent, static_cast<int>(argmax));
    EXPECT_EQ(full.target, static_cast<int>(argmax));
    EXPECT_NEAR(full.plan_cost, plan.cost, 1e-9 * plan.cost);
    // aucb walks its first delta steps.
    const std::size_t steps = std::min<std::size_t>(20, plan.path.size() - 1);
    ASSERT_EQ(r.path.size(), steps + 1);
    EXPECT_TRUE(std::equal(r.path.begin(), r.path.end(), plan.path.begin()));
    cut_cases += plan.path.size() - 1 > 20;
    ASSERT_EQ(r.waypoints.size(), 2u);
    EXPECT_EQ(r.waypoints, subsampleWaypoints(r.path, 2));
    EXPECT_EQ(r.waypoints.back(), r.agent);
    EXPECT_EQ(r.agent, r.path.back());
    EXPECT_EQ(r.agent_cell, g.feasible.cell(r.agent));
    ASSERT_EQ(r.path_cells.size(), r.path.size());
    for (std::size_t q = 0; q < r.path.size(); ++q)
      EXPECT_EQ(r.path_cells[q], g.feasible.cell(r.path[q]));
  }
  EXPECT_GT(cut_cases, 10);
}

TEST(AucbStrategy, HandlesDegenerateTargets)
{
  auto g = ajl_test::makeOpenGrid(10, 10);
  g.obstacle[g.geometry.linear(world::Cell{5, 5})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  Eigen::VectorXd acq = Eigen::VectorXd::Zero(g.feasible.size());
  const int agent = g.feasible.indexOf(world::Cell{2, 2});
  const int second = g.feasible.indexOf(world::Cell{8, 8});
  acq[agent] = 10.0;
  acq[second] = 5.0;
  std::mt19937 rng(0);
  std::ostringstream log;
  AucbStrategy s{StrategyParams()};
  s.setLog(&log);

  // argmax == agent cell: re-target to the best other cell and move there.
  StrategyResult r = s.next(g.feasible, agent, acq, rng);
  EXPECT_EQ(r.status, PlanStatus::kTargetIsStart);
  EXPECT_EQ(r.target, second);
  EXPECT_EQ(r.agent, second);
  EXPECT_GT(r.path.size(), 1u);
  EXPECT_NE(log.str().find("target_is_start"), std::string::npos);

  // Target in an obstacle: nearest F cell.
  StrategyRequest req;
  req.target = world::Cell{5, 5};
  r = s.next(g.feasible, agent, acq, rng, req);
  EXPECT_EQ(r.status, PlanStatus::kTargetOutsideF);
  const world::Cell t = g.feasible.cell(r.target);
  EXPECT_EQ(std::abs(t.i - 5) + std::abs(t.j - 5), 1);
  EXPECT_FALSE(r.message.empty());

  // Target off the grid.
  req.target = world::Cell{-20, 4};
  r = s.next(g.feasible, agent, acq, rng, req);
  EXPECT_EQ(r.status, PlanStatus::kTargetOutsideF);
  EXPECT_EQ(g.feasible.cell(r.target), (world::Cell{0, 4}));

  // Explicit target == agent.
  req.target = world::Cell{2, 2};
  r = s.next(g.feasible, agent, acq, rng, req);
  EXPECT_EQ(r.status, PlanStatus::kTargetIsStart);
  EXPECT_NE(r.agent, agent);

  // Per-call overrides of b_n and delta.
  req = StrategyRequest();
  req.measurements = 4;
  req.budget_steps = 3;
  acq[agent] = 0.0;
  r = s.next(g.feasible, agent, acq, rng, req);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.path.size(), 4u);
  EXPECT_EQ(r.waypoints.size(), 4u);
}

TEST(AucbStrategy, SingleCellWorldStays)
{
  auto g = ajl_test::makeOpenGrid(1, 1);
  std::mt19937 rng(0);
  AucbStrategy s{StrategyParams()};
  const StrategyResult r = s.next(g.feasible, 0, Eigen::VectorXd::Zero(1), rng);
  EXPECT_EQ(r.status, PlanStatus::kNoMotion);
  EXPECT_EQ(r.agent, 0);
  EXPECT_EQ(r.waypoints, (IndexPath{0, 0}));
}

TEST(AucbStrategy, SamplingPlannerDrivesAValidCellPath)
{
  // RRTstar on the A-UCB* objective: the path the agent walks is an 8-connected cell path on F that starts at the
  // agent, and with time to spare it reaches the argmax (the last waypoint is the end of the walked path).
  auto g = ajl_test::makeOpenGrid(30, 20);
  for (int j = 0; j < 15; ++j)
    g.obstacle[g.geometry.linear(world::Cell{14, j})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  Eigen::VectorXd acq = Eigen::VectorXd::Zero(g.feasible.size());
  const int agent = g.feasible.indexOf(world::Cell{3, 3});
  const int peak = g.feasible.indexOf(world::Cell{26, 3});
  acq[peak] = 1.0;
  StrategyParams p;
  p.planner = "RRTstar";
  p.planner_time_limit_s = 0.5;
  AucbStrategy s(p, true);
  std::mt19937 rng(0);
  const StrategyResult r = s.next(g.feasible, agent, acq, rng);
  EXPECT_TRUE(r.status == PlanStatus::kOk || r.status == PlanStatus::kTimeout) << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), agent);
  EXPECT_TRUE(isCellPath(*s.planner()->graph(), r.path));
  EXPECT_EQ(r.target, peak);
  if (r.status == PlanStatus::kOk)
  {
    EXPECT_EQ(r.path.back(), peak);
  }
  EXPECT_EQ(r.waypoints.back(), r.path.back());
}

TEST(AucbStrategy, UnknownPlannerNameIsRejected)
{
  StrategyParams p;
  p.planner = "RRTStar";  // wrong case
  try
  {
    AucbStrategy s(p);
    FAIL() << "an unknown planner name must throw";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("'RRTStar'"), std::string::npos) << what;
    EXPECT_NE(what.find("RRTstar"), std::string::npos) << what;  // the known names are listed
    EXPECT_NE(what.find("AUCBStar"), std::string::npos) << what;
  }
  p.planner = "AUCBStar";
  p.planner_time_limit_s = 0.0;
  EXPECT_THROW(AucbStrategy{p}, std::invalid_argument);
}
