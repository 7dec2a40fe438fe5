// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_path_planner.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/aucb_star_planner.h"
#include "active_jammer_localization/planning/cell_path.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "active_jammer_localization/planning/planner_factory.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
const GridPlannerParams& checked(const GridPlannerParams& p)
{
  checkGeometricPlannerName(p.planner);
  validateLambdas(p.lambda_len, p.lambda_info);
  if (p.connectivity != 4 && p.connectivity != 8)
    throw std::invalid_argument("GridPathPlanner: connectivity must be 4 or 8, got " + std::to_string(p.connectivity));
  if (!(p.time_limit_s > 0.0) || !std::isfinite(p.time_limit_s))
    throw std::invalid_argument("GridPathPlanner: time_limit_s must be finite and > 0, got " +
                                std::to_string(p.time_limit_s));
  return p;
}
}  // namespace

GridPathPlanner::GridPathPlanner(GridGraphConstPtr graph, const GridPlannerParams& params)
  : graph_(std::move(graph))
  , params_(checked(params))
  , si_(makeGridSpaceInformation(graph_))
  , planner_(makeGeometricPlanner(params_.planner, si_))
  , aucb_(params_.planner == kAucbStarName)
  , start_state_(si_->getStateSpace())
  , goal_state_(si_->getStateSpace())
{
  if (auto* aucb = dynamic_cast<AucbStarPlanner*>(planner_.get()))
  {
    aucb->setLambdaLen(params_.lambda_len);
    aucb->setLambdaInfo(params_.lambda_info);
    aucb->setConnectivity(params_.connectivity);
  }
}

GridPlan GridPathPlanner::plan(int start, int goal, const FeasibleVector& acquisition)
{
  const int n = static_cast<int>(graph_->size());
  if (start < 0 || start >= n || goal < 0 || goal >= n)
    throw std::invalid_argument("GridPathPlanner::plan: start " + std::to_string(start) + " or goal " +
                                std::to_string(goal) + " is not an F index (|F| = " + std::to_string(n) + ")");
  // The objective checks the map (size, finite values) before anything is planned.
  auto objective = std::make_shared<AcquisitionCostObjective>(si_, acquisition, params_.lambda_len,
                                                              params_.lambda_info, !aucb_);
  GridPlan out;
  if (start == goal)
  {
    out.status = ob::PlannerStatus::EXACT_SOLUTION;
    out.exact = true;
    out.path = {start};
    return out;
  }

  const GridStateSpace& space = *gridSpaceOf(si_);
  space.setIndex(start_state_.get(), start);
  space.setIndex(goal_state_.get(), goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
  // A quarter cell: a state that satisfies the goal lies inside the goal cell.
  pdef->setStartAndGoalStates(start_state_, goal_state_, 0.25 * graph_->resolution());
  pdef->setOptimizationObjective(objective);

  if (!aucb_ && planner_used_)
    planner_ = makeGeometricPlanner(params_.planner, si_);
  planner_used_ = true;
  planner_->setProblemDefinition(pdef);
  out.status = planner_->solve(aucb_ ? ob::plannerNonTerminatingCondition()
                                     : ob::timedPlannerTerminationCondition(params_.time_limit_s));
  if (const auto* aucb = dynamic_cast<const AucbStarPlanner*>(planner_.get()))
    out.expansions = aucb->search().expanded().size();

  const ob::PathPtr solution = pdef->getSolutionPath();
  const auto* geometric = solution ? solution->as<og::PathGeometric>() : nullptr;
  if (geometric == nullptr || geometric->getStateCount() == 0)
  {
    out.path = {start};
    return out;
  }
  out.path = toCellPath(*graph_, *geometric);
  out.cost = geometric->cost(objective).value();
  out.exact = pdef->hasExactSolution() && out.path.back() == goal;
  return out;
}

}  // namespace planning
}  // namespace active_jammer_localization
