// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_FEASIBLE_SET_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_FEASIBLE_SET_H

#include <cstdint>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief The feasible set F: free cells of the largest connected free region (SCENARIO_FORMAT.md).
 *
 * Connectivity is 8-neighbour without corner cutting: a diagonal step is allowed only when both
 * orthogonal neighbours it passes are free. Enclosed courtyards are therefore not part of F.
 * Cells of F are numbered 0..size()-1 in raster order, so F-indexed arrays (GP rasters,
 * acquisition maps) map to cells in O(1) both ways.
 */
class FeasibleSet
{
public:
  FeasibleSet() = default;

  /**
   * @brief Build F from an obstacle mask.
   * @param[in] geometry grid geometry
   * @param[in] obstacle one entry per cell in raster order, non-zero = obstacle
   * @throw std::invalid_argument when obstacle.size() != geometry.cellCount()
   */
  FeasibleSet(const GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle);

  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  const GridGeometry& geometry() const { return geometry_; }

  /** @brief Cell of F-index k. @throw std::out_of_range */
  const Cell& cell(std::size_t k) const { return cells_.at(k); }
  const std::vector<Cell>& cells() const { return cells_; }

  /** @brief F-index of a cell, or -1 when the cell is outside the grid or not in F. */
  int indexOf(const Cell& c) const { return geometry_.contains(c) ? index_of_linear_[geometry_.linear(c)] : -1; }
  bool contains(const Cell& c) const { return indexOf(c) >= 0; }

  /** @brief Per-cell F-index in raster order (-1 outside F). */
  const std::vector<int>& indexRaster() const { return index_of_linear_; }

  /** @brief Number of 8-connected (no corner cutting) free components found while building F. */
  int componentCount() const { return component_count_; }

  /** @brief The F cell nearest (Euclidean, in cells) to c, or -1 if F is empty. O(|F|). */
  int nearestIndex(const Cell& c) const;

private:
  GridGeometry geometry_;
  std::vector<Cell> cells_;
  std::vector<int> index_of_linear_;
  int component_count_ = 0;
};

/**
 * @brief Position in `cells` of the cell nearest to c (squared Euclidean distance in cells; the first on ties),
 *        or -1 when `cells` is empty. O(cells.size()).
 */
int nearestCellIndex(const std::vector<Cell>& cells, const Cell& c);

/**
 * @brief True when the 8-neighbour step from a to b (|di|,|dj| <= 1) stays on free cells and
 *        does not cut an obstacle corner. Cells outside the grid count as obstacles.
 */
bool stepAllowed(const GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle, const Cell& a,
                 const Cell& b);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_FEASIBLE_SET_H
