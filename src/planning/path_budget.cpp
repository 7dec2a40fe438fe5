// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/path_budget.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace planning
{
IndexPath cutPath(const IndexPath& path, double budget_steps)
{
  if (std::isnan(budget_steps) || budget_steps < 0.0)
    throw std::invalid_argument("cutPath: budget_steps must be >= 0 or infinity, got " +
                                std::to_string(budget_steps));
  if (path.empty() || std::isinf(budget_steps))
    return path;
  const double steps = std::floor(budget_steps);
  if (steps >= static_cast<double>(path.size() - 1))
    return path;
  return IndexPath(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(steps) + 1);
}

IndexPath subsampleWaypoints(const IndexPath& path, int count)
{
  if (count < 1)
    throw std::invalid_argument("subsampleWaypoints: count (b_n) must be >= 1, got " + std::to_string(count));
  if (path.empty())
    throw std::invalid_argument("subsampleWaypoints: empty path");
  const long steps = static_cast<long>(path.size()) - 1;
  IndexPath out;
  out.reserve(count);
  for (long m = 1; m <= count; ++m)
    out.push_back(path[static_cast<std::size_t>((m * steps + count - 1) / count)]);  // ceil(m * L / count)
  return out;
}

double pathLengthMetres(const GridGraph& graph, const IndexPath& path)
{
  double len = 0.0;
  for (std::size_t s = 1; s < path.size(); ++s)
  {
    const double di = graph.cellI(path[s]) - graph.cellI(path[s - 1]);
    const double dj = graph.cellJ(path[s]) - graph.cellJ(path[s - 1]);
    len += std::sqrt(di * di + dj * dj) * graph.resolution();
  }
  return len;
}

}  // namespace planning
}  // namespace active_jammer_localization
