// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_graph.h"

#include <cstdlib>

namespace active_jammer_localization
{
namespace planning
{
GridGraph::GridGraph(const world::FeasibleSet& feasible)
  : geometry_(feasible.geometry()), index_of_linear_(feasible.indexRaster()), cells_(feasible.cells())
{
  const std::size_t n = feasible.size();
  offset_.resize(n + 1);
  orth_count_.resize(n);
  neighbour_.reserve(8 * n);
  static const int kOrth[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  static const int kDiag[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (std::size_t k = 0; k < n; ++k)
  {
    offset_[k] = static_cast<std::uint32_t>(neighbour_.size());
    const int i = cells_[k].i;
    const int j = cells_[k].j;
    for (const auto& d : kOrth)
    {
      const int nb = indexOf(world::Cell{i + d[0], j + d[1]});
      if (nb >= 0)
        neighbour_.push_back(nb);
    }
    orth_count_[k] = static_cast<std::uint8_t>(neighbour_.size() - offset_[k]);
    // No corner cutting: both orthogonal cells swept by the diagonal must be in F (for F endpoints this is the
    // same as "free", since a free cell 8-adjacent to F through an allowed step is itself in F).
    for (const auto& d : kDiag)
    {
      const int nb = indexOf(world::Cell{i + d[0], j + d[1]});
      if (nb >= 0 && indexOf(world::Cell{i + d[0], j}) >= 0 && indexOf(world::Cell{i, j + d[1]}) >= 0)
        neighbour_.push_back(nb);
    }
  }
  offset_[n] = static_cast<std::uint32_t>(neighbour_.size());
  neighbour_.shrink_to_fit();
}

int GridGraph::nearestIndex(const world::Cell& c) const
{
  const int direct = indexOf(c);
  return direct >= 0 ? direct : world::nearestCellIndex(cells_, c);
}

bool GridGraph::stepAllowed(int a, int b) const
{
  if (a < 0 || b < 0 || a >= static_cast<int>(size()) || b >= static_cast<int>(size()))
    return false;
  for (std::uint32_t e = offset_[a]; e < offset_[a + 1]; ++e)
    if (neighbour_[e] == b)
      return true;
  return false;
}

}  // namespace planning
}  // namespace active_jammer_localization
