// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SPACE_INFORMATION_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SPACE_INFORMATION_H

#include <ompl/base/SpaceInformation.h>

#include "active_jammer_localization/planning/grid_graph.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief A set-up SpaceInformation over F: GridStateSpace (its default sampler draws F cells) +
 *        FeasibleCellValidityChecker + GridMotionValidator.
 * @throw std::invalid_argument when graph is null or empty
 */
ompl::base::SpaceInformationPtr makeGridSpaceInformation(GridGraphConstPtr graph);

/** @brief Convenience: build the GridGraph of F and its SpaceInformation. */
ompl::base::SpaceInformationPtr makeGridSpaceInformation(const world::FeasibleSet& feasible);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SPACE_INFORMATION_H
