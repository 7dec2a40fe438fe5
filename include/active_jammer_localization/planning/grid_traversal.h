// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_TRAVERSAL_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_TRAVERSAL_H

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief The cells a straight map-frame segment touches, in order (Amanatides & Woo voxel traversal).
 *
 * Starts in the cell of the first point; each next() enters the next cell: an orthogonal step, or a diagonal one where
 * the segment passes exactly (within 1e-9 cells) through a cell corner. The walk ends in the cell of the second point;
 * when rounding leaves it one boundary short of that cell, done() is true anyway and reachedEnd() is false. The one
 * cell walk of the planning module: GridMotionValidator checks it, toCellPath() turns it into grid steps.
 */
class GridTraversal
{
public:
  /** @param[in] x1, y1, x2, y2 segment end points in the map frame [m] */
  GridTraversal(const world::GridGeometry& geometry, double x1, double y1, double x2, double y2);

  /** @brief The cell the walk is in. */
  const world::Cell& cell() const { return cell_; }
  /** @brief The cell of the segment's second point. */
  const world::Cell& endCell() const { return end_; }
  /** @brief No further cell to enter. */
  bool done() const;
  /** @brief The walk is in endCell(). */
  bool reachedEnd() const { return cell_ == end_; }

  /**
   * @brief Enter the next cell (call only while !done()).
   * @return segment parameter t in [0, 1] at which the new cell is entered
   */
  double next();
  /** @brief The last next() went through a corner (both coordinates changed). */
  bool diagonal() const { return diagonal_; }
  /** @brief Step direction along i and j (-1, 0, +1). */
  int stepI() const { return si_; }
  int stepJ() const { return sj_; }

private:
  world::Cell cell_;
  world::Cell end_;
  int si_ = 0;
  int sj_ = 0;
  double t_max_u_;
  double t_max_v_;
  double t_delta_u_;
  double t_delta_v_;
  bool diagonal_ = false;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_TRAVERSAL_H
