// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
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
 * planners (RRT*, PRM*) run on the same space and objective as AucbStarPlanner. The graph gives the cell <-> F index
 * maps. Longest valid segment: a quarter cell.
 */
class GridStateSpace : public ompl::base::RealVectorStateSpace
{
public:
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

private:
  GridGraphConstPtr graph_;
};

/** @brief A state is valid when its cell is in F. */
class FeasibleCellValidityChecker : public ompl::base::StateValidityChecker
{
public:
  explicit FeasibleCellValidityChecker(const ompl::base::SpaceInformationPtr& si);
  bool isValid(const ompl::base::State* state) const override;

private:
  const GridStateSpace* space_;
};

/**
 * @brief Exact motion check on the grid: the segment's cell traversal (every cell the segment touches, in order) must
 *        stay in F, and where it passes exactly through a cell corner the diagonal step must not cut an obstacle
 *        corner. For a step between 8-neighbour centres this is world::stepAllowed.
 */
class GridMotionValidator : public ompl::base::MotionValidator
{
public:
  explicit GridMotionValidator(const ompl::base::SpaceInformationPtr& si);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

private:
  /** @return fraction of the segment that is valid (1 = whole segment). */
  double validFraction(const ompl::base::State* s1, const ompl::base::State* s2) const;
  const GridStateSpace* space_;
};

/**
 * @brief A set-up SpaceInformation over F: GridStateSpace + FeasibleCellValidityChecker + GridMotionValidator.
 * @throw std::invalid_argument when graph is null or empty
 */
ompl::base::SpaceInformationPtr makeGridSpaceInformation(GridGraphConstPtr graph);

/** @brief Convenience: build the GridGraph of F and its SpaceInformation. */
ompl::base::SpaceInformationPtr makeGridSpaceInformation(const world::FeasibleSet& feasible);

/** @brief The GridStateSpace of si, or nullptr when si uses another space. */
const GridStateSpace* gridSpaceOf(const ompl::base::SpaceInformationPtr& si);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_STATE_SPACE_H
