// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/aucb_strategy.h"

#include <sstream>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/path_budget.h"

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
}  // namespace

AucbStrategy::AucbStrategy(const StrategyParams& params, bool unlimited)
  : SamplingStrategy(unlimitedIf(params, unlimited)), unlimited_(unlimited)
{
  validateLambdas(params.lambda_len, params.lambda_info);
}

void AucbStrategy::bind(const world::FeasibleSet& feasible)
{
  const world::GridGeometry& g = feasible.geometry();
  if (planner_ && bound_ == &feasible && bound_size_ == feasible.size() && bound_nx_ == g.nx && bound_ny_ == g.ny)
    return;
  planner_ = std::make_shared<AucbStarPlanner>(makeGridSpaceInformation(feasible));
  planner_->setLambdaLen(params_.lambda_len);
  planner_->setLambdaInfo(params_.lambda_info);
  planner_->setConnectivity(params_.connectivity);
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

  CellPlan plan = planner_->planCells(agent, goal, acquisition);
  if (plan.status != PlanStatus::kOk && plan.status != PlanStatus::kTargetIsStart)
  {
    if (out.status == PlanStatus::kOk)
      out.status = plan.status;
    if (!msg.str().empty())
      msg << "; ";
    msg << plan.message;
  }
  out.message = msg.str();
  out.target = plan.goal;
  out.plan_cost = plan.cost;
  out.path = cutPath(plan.path, budget_steps);
  out.waypoints = subsampleWaypoints(out.path, measurements);
  out.agent = out.path.back();
  out.length_m = pathLengthMetres(*planner_->graph(), out.path);
}

}  // namespace planning
}  // namespace active_jammer_localization
