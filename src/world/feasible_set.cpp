// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/feasible_set.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace world
{
namespace
{
bool isObstacle(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle, const Cell& c)
{
  return !g.contains(c) || obstacle[g.linear(c)] != 0;
}
}  // namespace

bool stepAllowed(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle, const Cell& a, const Cell& b)
{
  if (isObstacle(g, obstacle, a) || isObstacle(g, obstacle, b))
    return false;
  const int di = b.i - a.i;
  const int dj = b.j - a.j;
  if (di == 0 || dj == 0)
    return true;
  // A diagonal step must not cut a building corner: both orthogonal cells it sweeps must be free.
  return !isObstacle(g, obstacle, Cell{a.i + di, a.j}) && !isObstacle(g, obstacle, Cell{a.i, a.j + dj});
}

FeasibleSet::FeasibleSet(const GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle)
  : geometry_(geometry)
{
  const std::size_t n = geometry.cellCount();
  if (obstacle.size() != n)
    throw std::invalid_argument("FeasibleSet: obstacle mask has " + std::to_string(obstacle.size()) +
                                " entries, grid has " + std::to_string(n) + " cells");

  // Label components with an explicit stack (no recursion: grids can hold 10^6 cells).
  std::vector<int> label(n, -1);
  std::vector<std::size_t> component_size;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start)
  {
    if (obstacle[start] != 0 || label[start] >= 0)
      continue;
    const int id = static_cast<int>(component_size.size());
    component_size.push_back(0);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty())
    {
      const Cell c = geometry.cellOfLinear(stack.back());
      stack.pop_back();
      ++component_size[id];
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          if (di == 0 && dj == 0)
            continue;
          const Cell nb{c.i + di, c.j + dj};
          if (!stepAllowed(geometry, obstacle, c, nb))
            continue;
          const std::size_t k = geometry.linear(nb);
          if (label[k] < 0)
          {
            label[k] = id;
            stack.push_back(k);
          }
        }
    }
  }
  component_count_ = static_cast<int>(component_size.size());

  index_of_linear_.assign(n, -1);
  if (component_size.empty())
    return;
  int largest = 0;
  for (int id = 1; id < component_count_; ++id)
    if (component_size[id] > component_size[largest])
      largest = id;  // ties keep the first in raster order: deterministic
  cells_.reserve(component_size[largest]);
  for (std::size_t k = 0; k < n; ++k)
    if (label[k] == largest)
    {
      index_of_linear_[k] = static_cast<int>(cells_.size());
      cells_.push_back(geometry.cellOfLinear(k));
    }
}

int nearestCellIndex(const std::vector<Cell>& cells, const Cell& c)
{
  int best = -1;
  long best_d2 = std::numeric_limits<long>::max();
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    const long di = cells[k].i - c.i;
    const long dj = cells[k].j - c.j;
    const long d2 = di * di + dj * dj;
    if (d2 < best_d2)
    {
      best_d2 = d2;
      best = static_cast<int>(k);
    }
  }
  return best;
}

int FeasibleSet::nearestIndex(const Cell& c) const
{
  const int direct = indexOf(c);
  return direct >= 0 ? direct : nearestCellIndex(cells_, c);
}

}  // namespace world
}  // namespace active_jammer_localization
