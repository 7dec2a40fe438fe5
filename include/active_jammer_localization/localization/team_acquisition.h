// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TEAM_ACQUISITION_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TEAM_ACQUISITION_H

#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief One robot's share of a team acquisition: its map and the target its planner plans to. */
struct TeamTarget
{
  AcquireResult acquire;         //!< what acquire() said (exploitation, local step, search)
  world::Cell target;            //!< acquire's target, else the argmax of the robot's acquisition map
  Eigen::VectorXd acquisition;   //!< the robot's acquisition map over F
};

/**
 * @brief Targets for every robot of a team after an update, for planners that run elsewhere (gp_mapper publishes
 *        each robot's map and target to that robot's aucb_planner).
 *
 * Robots in index order; coordinated: before robot r acquires, the localizer's commitments are the cells the other
 * robots may still be driving to (`goals`) and the new targets of robots 0..r-1, so no two robots get the same target
 * and each plans on the variance after hallucinated readings there (JammerLocalizer::commit(), the target as the
 * reading cell). Independent: every robot acquires alone. Leaves no commitment behind.
 * @param[in] goals per robot (size = loc.robots()): the cells it may be driving to, e.g. the target its planner last
 *            reported and the one it was given last; empty = unknown
 * @throw std::invalid_argument on a goals size mismatch, and what acquire() throws (no reading yet, rm/ris)
 */
std::vector<TeamTarget> acquireTeam(JammerLocalizer& loc, const std::vector<std::vector<world::Cell>>& goals,
                                    bool coordinated);

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TEAM_ACQUISITION_H
