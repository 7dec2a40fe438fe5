// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_PATH_BUDGET_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_PATH_BUDGET_H

#include "active_jammer_localization/planning/grid_graph.h"
#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief Cut a path after budget_steps grid steps (paper: delta). One step = one move to an 8-neighbour, diagonal
 *        or not. A path with at most budget_steps steps, or budget_steps = inf, is returned unchanged.
 * @param[in] path F indices, start first
 * @param[in] budget_steps delta >= 0 [steps], or kInfiniteBudget; fractional values are floored
 * @throw std::invalid_argument when budget_steps is negative or NaN
 */
IndexPath cutPath(const IndexPath& path, double budget_steps);

/**
 * @brief Uniformly subsample a (cut) path into count waypoints by step index; the last waypoint is the path end.
 *
 * With L = path.size() - 1 steps, waypoint m (m = 1..count) is path[ceil(m * L / count)]. The start (where the agent
 * already stands) is not a waypoint unless L = 0. Paths shorter than count steps repeat cells, so there are always
 * exactly count waypoints (count readings per iteration, paper b_n).
 * @throw std::invalid_argument when count < 1 or path is empty
 */
IndexPath subsampleWaypoints(const IndexPath& path, int count);

/** @brief Metric length of a path of 8-neighbour steps [m]. */
double pathLengthMetres(const GridGraph& graph, const IndexPath& path);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_PATH_BUDGET_H
