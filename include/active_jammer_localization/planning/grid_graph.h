// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_GRAPH_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_GRAPH_H

#include <cstdint>
#include <memory>
#include <vector>

#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief The motion graph over F: precomputed neighbour lists (CSR) in F indices.
 *
 * Vertices are the cells of F, numbered like world::FeasibleSet. Each vertex lists its 4-neighbours
 * in F first, then its diagonal neighbours whose step does not cut an obstacle corner (both
 * orthogonal cells it sweeps are in F). A 4-connected search uses only the first part of each list.
 * The graph copies what it needs from the FeasibleSet, so it does not depend on its lifetime.
 */
class GridGraph
{
public:
  /** @brief Build the neighbour lists of F. O(|F|). */
  explicit GridGraph(const world::FeasibleSet& feasible);

  std::size_t size() const { return cells_.size(); }
  const world::GridGeometry& geometry() const { return geometry_; }
  double resolution() const { return geometry_.resolution; }  //!< [m/cell]

  /** @brief F index of a cell, or -1 outside the grid / not in F. */
  int indexOf(const world::Cell& c) const
  {
    return geometry_.contains(c) ? index_of_linear_[geometry_.linear(c)] : -1;
  }
  /** @brief Cell of F index k (no bounds check). */
  const world::Cell& cell(int k) const { return cells_[k]; }
  int cellI(int k) const { return cells_[k].i; }
  int cellJ(int k) const { return cells_[k].j; }
  /** @brief Map-frame centre of F cell k [m]. */
  double centerX(int k) const { return geometry_.centerX(cells_[k].i); }
  double centerY(int k) const { return geometry_.centerY(cells_[k].j); }

  /** @brief First neighbour slot of k. */
  std::uint32_t neighbourBegin(int k) const { return offset_[k]; }
  /** @brief One past the last 4-neighbour slot of k. */
  std::uint32_t orthogonalEnd(int k) const { return offset_[k] + orth_count_[k]; }
  /** @brief One past the last neighbour slot of k for connectivity 4 or 8. */
  std::uint32_t neighbourEnd(int k, int connectivity) const
  {
    return connectivity == 4 ? orthogonalEnd(k) : offset_[k + 1];
  }
  /** @brief F index stored in neighbour slot e. */
  int neighbour(std::uint32_t e) const { return neighbour_[e]; }

  /** @brief F index of the F cell nearest (Euclidean, cells) to c; -1 if F is empty. O(|F|) when c is not in F. */
  int nearestIndex(const world::Cell& c) const;

  /** @brief True when a and b are 8-neighbours in F and the step does not cut a corner. */
  bool stepAllowed(int a, int b) const;

  /** @brief Number of directed edges (neighbour slots). */
  std::size_t edgeCount() const { return neighbour_.size(); }

private:
  world::GridGeometry geometry_;
  std::vector<int> index_of_linear_;
  std::vector<world::Cell> cells_;  // i and j side by side: the heuristic reads both per neighbour
  std::vector<std::uint32_t> offset_;  // size()+1
  std::vector<std::uint8_t> orth_count_;
  std::vector<int> neighbour_;
};

using GridGraphPtr = std::shared_ptr<GridGraph>;
using GridGraphConstPtr = std::shared_ptr<const GridGraph>;

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_GRAPH_H
