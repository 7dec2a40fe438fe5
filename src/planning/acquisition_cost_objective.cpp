// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/acquisition_cost_objective.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ompl/base/goals/GoalRegion.h>

#include "active_jammer_localization/planning/grid_state_space.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

FeasibleVector normalizeAcquisition(const FeasibleVector& raw)
{
  if (raw.size() == 0)
    return raw;
  for (Eigen::Index k = 0; k < raw.size(); ++k)
    if (!std::isfinite(raw[k]))
    {
      std::ostringstream msg;
      msg << "normalizeAcquisition: acquisition value at F index " << k << " is not finite (" << raw[k] << ")";
      throw std::invalid_argument(msg.str());
    }
  const double lo = raw.minCoeff();
  const double hi = raw.maxCoeff();
  // A constant map carries no preference: all zeros, so the planner degenerates to shortest paths.
  if (!(hi > lo))
    return FeasibleVector::Zero(raw.size());
  FeasibleVector a = (raw.array() - lo) / (hi - lo);
  return a.cwiseMax(0.0).cwiseMin(1.0);
}

void validateLambdas(double lambda_len, double lambda_info)
{
  std::ostringstream msg;
  if (!std::isfinite(lambda_len) || !std::isfinite(lambda_info))
    msg << "lambda_len (" << lambda_len << ") and lambda_info (" << lambda_info << ") must be finite";
  else if (lambda_info < 0.0)
    msg << "lambda_info must be >= 0, got " << lambda_info;
  else if (!(lambda_len > lambda_info))
    msg << "lambda_len (" << lambda_len << ") must exceed lambda_info (" << lambda_info
        << ") so that every edge cost (lambda_len - lambda_info * a) * |x - x'| stays positive";
  if (!msg.str().empty())
    throw std::invalid_argument("A-UCB* weights: " + msg.str());
}

AcquisitionCostObjective::AcquisitionCostObjective(const ob::SpaceInformationPtr& si,
                                                   const FeasibleVector& acquisition, double lambda_len,
                                                   double lambda_info, bool interpolate_motion_cost)
  : ob::StateCostIntegralObjective(si, interpolate_motion_cost)
  , lambda_len_(lambda_len)
  , lambda_info_(lambda_info)
  , space_(&requireGridSpace(si, "AcquisitionCostObjective"))
{
  validateLambdas(lambda_len, lambda_info);
  const std::size_t n = space_->graph()->size();
  if (static_cast<std::size_t>(acquisition.size()) != n)
    throw std::invalid_argument("AcquisitionCostObjective: acquisition has " + std::to_string(acquisition.size()) +
                                " values, the feasible set has " + std::to_string(n) + " cells");
  normalized_ = std::make_shared<const FeasibleVector>(normalizeAcquisition(acquisition));
  description_ = "A-UCB* acquisition cost (lambda_len - lambda_info * a) per metre";
  // Informed planners (BIT*, informed RRT*, rejection sampling) prune by cost-to-come + cost-to-go; without this
  // bound they take every state for a possible goal and BIT* tries straight edges to the goal only.
  setCostToGoHeuristic([this](const ob::State* s, const ob::Goal* goal) {
    const auto* region = dynamic_cast<const ob::GoalRegion*>(goal);
    if (region == nullptr)
      return identityCost();
    return ob::Cost(minCostFactor() * std::max(0.0, region->distanceGoal(s) - region->getThreshold()));
  });
}

ob::Cost AcquisitionCostObjective::stateCost(const ob::State* s) const
{
  const int k = space_->indexOf(s);
  return ob::Cost(k >= 0 ? costFactor(k) : lambda_len_);
}

ob::Cost AcquisitionCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const
{
  // Every cost factor is >= lambda_len - lambda_info and every path is at least the straight line: admissible.
  return ob::Cost(minCostFactor() * si_->distance(s1, s2));
}

}  // namespace planning
}  // namespace active_jammer_localization
