// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_CELL_PATH_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_CELL_PATH_H

#include <ompl/geometric/PathGeometric.h>

#include "active_jammer_localization/planning/grid_graph.h"
#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief The 8-connected cell path a robot drives along a continuous OMPL path over a GridStateSpace.
 *
 * Each segment is walked exactly (GridTraversal: every cell it touches, in order, so no corner is cut), the
 * staircases that walk leaves along a slanted segment become diagonal steps where those do not cut an obstacle corner,
 * and loops (a cell entered twice) are cut out. A path of 8-neighbour cell centres (AucbStarPlanner's) comes back
 * unchanged. Every step of the result is a GridGraph::stepAllowed() move.
 * @param[in] graph the graph of F of the path's space
 * @param[in] path states of a GridStateSpace whose segments are valid motions (GridMotionValidator)
 * @return F indices, the start state's cell first; empty for an empty path
 * @throw std::invalid_argument when a state or a segment leaves F (the path was not validated)
 */
IndexPath toCellPath(const GridGraph& graph, const ompl::geometric::PathGeometric& path);

/** @brief True when every step of path is a GridGraph::stepAllowed() move (8-connected, no corner cutting). */
bool isCellPath(const GridGraph& graph, const IndexPath& path);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_CELL_PATH_H
