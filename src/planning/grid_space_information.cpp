// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_space_information.h"

#include <memory>

#include "active_jammer_localization/planning/feasible_cell_validity_checker.h"
#include "active_jammer_localization/planning/grid_motion_validator.h"
#include "active_jammer_localization/planning/grid_state_space.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

ob::SpaceInformationPtr makeGridSpaceInformation(GridGraphConstPtr graph)
{
  auto space = std::make_shared<GridStateSpace>(std::move(graph));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FeasibleCellValidityChecker>(si));
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si));
  si->setup();
  return si;
}

ob::SpaceInformationPtr makeGridSpaceInformation(const world::FeasibleSet& feasible)
{
  return makeGridSpaceInformation(std::make_shared<const GridGraph>(feasible));
}

}  // namespace planning
}  // namespace active_jammer_localization
