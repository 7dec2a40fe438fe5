// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/aucb_strategy.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/path_budget.h"
#include "active_jammer_localization/planning/planner_factory.h"

namespace active_jammer_localization
{
namespace planning
{
namespace
{
StrategyParams unlimitedIf(StrategyParams p, bool unlimited)
{
  if (unlimited)
    p.budget_steps = kInfiniteBudget;
  return p;
}

/** Index of the largest value, skipping `skip`; the first one on ties. -1 if nothing is left. */
int argmaxExcept(const FeasibleVector& a, int skip)
{
  int best = -1;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (k != skip && (best < 0 || a[k] > a[best]))
      best = static_cast<int>(k);
  return best;
}

GridPlannerParams plannerParamsOf(const StrategyParams& p)
{
  GridPlannerParams g;
  g.planner = p.planner;
  g.lambda_len = p.lambda_len;
  g.lambda_info = p.lambda_info;
  g.connectivity = p.connectivity;
  g.time_limit_s = p.planner_time_limit_s;
  return g;
}
}  // namespace

AucbStrategy::AucbStrategy(const StrategyParams& params, bool unlimited)
  : SamplingStrategy(unlimitedIf(params, unlimited)), unlimited_(unlimited)
{
  validateLambdas(params.lambda_len, params.lambda_info);
  checkGeometricPlannerName(params.planner);
  if (!(params.planner_time_limit_s > 0.0) || !std::isfinite(params.planner_time_limit_s))
    throw std::invalid_argument("sampling strategy: planner_time_limit_s must be finite and > 0, got " +
                                std::to_string(params.planner_time_limit_s));
}

void AucbStrategy::bind(const world::FeasibleSet& feasible)
{
  const world::GridGeometry& g = feasible.geometry();
  if (planner_ && bound_ == &feasible && bound_size_ == feasible.size() && bound_nx_ == g.nx && bound_ny_ == g.ny)
    return;
  planner_ = std::make_unique<GridPathPlanner>(std::make_shared<const GridGraph>(feasible), plannerParamsOf(params_));
  bound_ = &feasible;
  bound_size_ = feasible.size();
  bound_nx_ = g.nx;
  bound_ny_ = g.ny;
}

void AucbStrategy::plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition,
                        std::mt19937& /*rng*/, const std::optional<world::Cell>& target, int measurements,
                        double budget_steps, StrategyResult& out)
{
  bind(feasible);
  std::ostringstream msg;
  int goal;
  if (target)
  {
    goal = feasible.indexOf(*target);
    if (goal < 0)
    {
      goal = planner_->graph()->nearestIndex(*target);
      out.status = PlanStatus::kTargetOutsideF;
      msg << "target (" << target->i << ", " << target->j << ") is not in F; snapped to the nearest F cell ("
          << feasible.cell(goal).i << ", " << feasible.cell(goal).j << ")";
    }
  }
  else
  {
    goal = argmaxExcept(acquisition, -1);  // x_c = argmax of the acquisition over F
  }
  if (goal == agent)
  {
    // Measuring where we stand again is a wasted iteration: go for the best other cell instead.
    const int other = argmaxExcept(acquisition, agent);
    if (out.status == PlanStatus::kOk)
      out.status = other >= 0 ? PlanStatus::kTargetIsStart : PlanStatus::kNoMotion;
    if (!msg.str().empty())
      msg << "; ";
    msg << "target equals the agent cell (" << feasible.cell(agent).i << ", " << feasible.cell(agent).j << ")";
    if (other >= 0)
    {
      msg << "; re-targeted to the best other cell (" << feasible.cell(other).i << ", " << feasible.cell(other).j
          << ")";
      goal = other;
    }
    else
    {
      msg << "; F has no other cell, staying";
    }
  }

  const GridPlan plan = planner_->plan(agent, goal, acquisition);
  if (!plan.exact)
  {
    // Only a sampling planner can miss the goal: F is one connected region, which AUCBStar searches completely.
    if (out.status == PlanStatus::kOk)
      out.status = PlanStatus::kTimeout;
    if (!msg.str().empty())
      msg << "; ";
    const world::Cell& end = feasible.cell(plan.path.back());
    msg << planner_->params().planner << " did not reach the target (" << feasible.cell(goal).i << ", "
        << feasible.cell(goal).j << ") within " << planner_->params().time_limit_s << " s ("
        << plan.status.asString() << "); "
        << (plan.path.size() > 1 ? "driving its approximate path to (" + std::to_string(end.i) + ", " +
                                       std::to_string(end.j) + ")"
                                 : std::string("staying"));
  }
  out.message = msg.str();
  out.target = goal;
  out.plan_cost = plan.cost;
  out.path = cutPath(plan.path, budget_steps);
  out.waypoints = subsampleWaypoints(out.path, measurements);
  out.agent = out.path.back();
  out.length_m = pathLengthMetres(*planner_->graph(), out.path);
}

}  // namespace planning
}  // namespace active_jammer_localization
