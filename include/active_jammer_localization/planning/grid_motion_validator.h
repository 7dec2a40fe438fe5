// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_MOTION_VALIDATOR_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_MOTION_VALIDATOR_H

#include <utility>

#include <ompl/base/MotionValidator.h>

#include "active_jammer_localization/planning/grid_state_space.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief Exact motion check on the grid: the segment's cell traversal (GridTraversal: every cell the segment touches,
 *        in order) must stay in F, and where it passes exactly through a cell corner the diagonal step must not cut an
 *        obstacle corner. For a step between 8-neighbour centres this is world::stepAllowed.
 */
class GridMotionValidator : public ompl::base::MotionValidator
{
public:
  /** @throw std::invalid_argument when the state space of si is not a GridStateSpace */
  explicit GridMotionValidator(const ompl::base::SpaceInformationPtr& si);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

private:
  /** @return fraction of the segment that is valid (1 = whole segment). */
  double validFraction(const ompl::base::State* s1, const ompl::base::State* s2) const;
  const GridStateSpace* space_;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_MOTION_VALIDATOR_H
