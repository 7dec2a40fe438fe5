// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/ClassForward.h>

#include "active_jammer_localization/planning/grid_graph.h"

namespace active_jammer_localization
{
namespace planning
{
OMPL_CLASS_FORWARD(GridStateSpace);

/**
 * @brief OMPL state space of the grid: map-frame (x, y) [m] over the grid extent, a state stands for the cell
 *        that contains it; grid planners put states on cell centres.
 *
 * A continuous RealVectorStateSpace(2) (Euclidean distance in metres, linear interpolation), so OMPL's sampling
 * planners (RRT*, PRM*, BIT*, ...) run on the same space and objective as AucbStarPlanner. The graph gives the cell
 * <-> F index maps. Longest valid segment: a quarter cell. The default sampler is a FeasibleCellStateSampler
 * (uniform over the cells of F), so sampling planners do not waste samples on buildings.
 */
class GridStateSpace : public ompl::base::RealVectorStateSpace
{
public:
  /** @throw std::invalid_argument when graph is null or empty */
  explicit GridStateSpace(GridGraphConstPtr graph);

  const GridGraphConstPtr& graph() const { return graph_; }
  /** @brief F index of the cell holding state s, or -1 outside F. */
  int indexOf(const ompl::base::State* s) const;
  /** @brief Cell holding state s (may be outside the grid). */
  world::Cell cellOf(const ompl::base::State* s) const;
  /** @brief Put s on the centre of F cell k. */
  void setIndex(ompl::base::State* s, int k) const;
  /** @brief Put s on the centre of cell c (any cell, F or not). */
  void setCell(ompl::base::State* s, const world::Cell& c) const;

  /** @brief A FeasibleCellStateSampler. */
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

private:
  GridGraphConstPtr graph_;
};

/** @brief The GridStateSpace of si, or nullptr when si is null or uses another space. */
const GridStateSpace* gridSpaceOf(const ompl::base::SpaceInformationPtr& si);

/**
 * @brief The GridStateSpace of si.
 * @param[in] who class name for the error message
 * @throw std::invalid_argument when si is null or uses another space
 */
const GridStateSpace& requireGridSpace(const ompl::base::SpaceInformationPtr& si, const char* who);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H
