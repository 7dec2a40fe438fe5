// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/feasible_cell_validity_checker.h"

namespace active_jammer_localization
{
namespace planning
{
FeasibleCellValidityChecker::FeasibleCellValidityChecker(const ompl::base::SpaceInformationPtr& si)
  : ompl::base::StateValidityChecker(si), space_(&requireGridSpace(si, "FeasibleCellValidityChecker"))
{
}

bool FeasibleCellValidityChecker::isValid(const ompl::base::State* state) const
{
  return space_->indexOf(state) >= 0;
}

}  // namespace planning
}  // namespace active_jammer_localization
