// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_VALIDITY_CHECKER_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_VALIDITY_CHECKER_H

#include <ompl/base/StateValidityChecker.h>

#include "active_jammer_localization/planning/grid_state_space.h"

namespace active_jammer_localization
{
namespace planning
{
/** @brief A state is valid when its cell is in F (a state on a building, a courtyard or off the grid is not). */
class FeasibleCellValidityChecker : public ompl::base::StateValidityChecker
{
public:
  /** @throw std::invalid_argument when the state space of si is not a GridStateSpace */
  explicit FeasibleCellValidityChecker(const ompl::base::SpaceInformationPtr& si);
  bool isValid(const ompl::base::State* state) const override;

private:
  const GridStateSpace* space_;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_VALIDITY_CHECKER_H
