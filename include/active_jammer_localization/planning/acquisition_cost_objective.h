// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_ACQUISITION_COST_OBJECTIVE_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_ACQUISITION_COST_OBJECTIVE_H

#include <memory>

#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/util/ClassForward.h>

#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief Min-max normalise an acquisition map over F to [0, 1]; a constant map gives all zeros.
 * @throw std::invalid_argument when a value is NaN or infinite
 */
FeasibleVector normalizeAcquisition(const FeasibleVector& raw);

/**
 * @brief Check the A-UCB* weights: both finite, lambda_info >= 0 and lambda_len > lambda_info, so every cost factor
 *        lambda_len - lambda_info * a (a in [0, 1]) is positive.
 * @throw std::invalid_argument naming the offending value
 */
void validateLambdas(double lambda_len, double lambda_info);

class GridStateSpace;
OMPL_CLASS_FORWARD(AcquisitionCostObjective);

/**
 * @brief A-UCB* objective (paper Sec. 3.3): state cost lambda_len - lambda_info * a~(x) per metre, a~ = the acquisition
 *        normalised to [0, 1] over F.
 *
 * With the trapezoid rule of StateCostIntegralObjective (interpolation off, the default) the motion cost between two
 * cell centres is exactly c(x, x') = (lambda_len - lambda_info * (a~(x) + a~(x')) / 2) * |x - x'|, |x - x'| in metres
 * (Euclidean in map frame). motionCostHeuristic is (lambda_len - lambda_info) * |x - x'|: admissible, so A* is optimal;
 * the cost-to-go heuristic (informed planners such as BIT*) is the same bound to a goal region.
 * States outside F get cost factor lambda_len (a~ = 0). Turn interpolation on for sampling planners whose edges span
 * many cells (RRT*): then the integral is subdivided at the space's valid-segment resolution.
 * The objective is immutable after construction: all methods are const.
 */
class AcquisitionCostObjective : public ompl::base::StateCostIntegralObjective
{
public:
  /**
   * @param[in] si space information whose state space is a GridStateSpace
   * @param[in] acquisition one value per F index, raw or already normalised (normalised again here)
   * @param[in] lambda_len travel weight [1/m]
   * @param[in] lambda_info information weight [1/m]
   * @param[in] interpolate_motion_cost subdivide long motions (for RRT-star, PRM-star)
   * @throw std::invalid_argument on a non-grid state space, a size mismatch, non-finite values or bad lambdas
   */
  AcquisitionCostObjective(const ompl::base::SpaceInformationPtr& si, const FeasibleVector& acquisition,
                           double lambda_len, double lambda_info, bool interpolate_motion_cost = false);

  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;

  double lambdaLen() const { return lambda_len_; }
  double lambdaInfo() const { return lambda_info_; }
  /** @brief Normalised acquisition a~ over F. */
  const FeasibleVector& normalizedAcquisition() const { return *normalized_; }
  /** @brief Shared handle to a~ (cheap to pass on). */
  const std::shared_ptr<const FeasibleVector>& normalizedAcquisitionPtr() const { return normalized_; }
  /** @brief Cost factor of F cell k: lambda_len - lambda_info * a~(k) [1/m]. */
  double costFactor(int k) const { return lambda_len_ - lambda_info_ * (*normalized_)[k]; }
  /** @brief Smallest possible cost factor, lambda_len - lambda_info [1/m]. */
  double minCostFactor() const { return lambda_len_ - lambda_info_; }

private:
  std::shared_ptr<const FeasibleVector> normalized_;
  double lambda_len_;
  double lambda_info_;
  const GridStateSpace* space_;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_ACQUISITION_COST_OBJECTIVE_H
