// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/cell_path.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "active_jammer_localization/planning/grid_traversal.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

namespace
{
std::string cellText(const world::Cell& c)
{
  return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
}

bool diagonalNeighbours(const GridGraph& graph, int a, int b)
{
  return std::abs(graph.cellI(a) - graph.cellI(b)) == 1 && std::abs(graph.cellJ(a) - graph.cellJ(b)) == 1;
}

/** Appends cells, cutting loops: a cell already on the path truncates the path back to it. */
class LoopFreePath
{
public:
  explicit LoopFreePath(const GridGraph& graph) : graph_(graph) {}

  void push(int k)
  {
    if (!path_.empty() && path_.back() == k)
      return;
    if (!path_.empty() && !graph_.stepAllowed(path_.back(), k))
      throw std::invalid_argument("toCellPath: the path jumps from " + cellText(graph_.cell(path_.back())) + " to " +
                                  cellText(graph_.cell(k)) + " (not a valid grid step)");
    const auto seen = position_.find(k);
    if (seen != position_.end())
    {
      for (std::size_t q = seen->second + 1; q < path_.size(); ++q)
        position_.erase(path_[q]);
      path_.resize(seen->second + 1);
      return;
    }
    position_.emplace(k, path_.size());
    path_.push_back(k);
  }
  /** Replace the last cell (a staircase corner) by k. */
  void replaceBack(int k)
  {
    position_.erase(path_.back());
    path_.pop_back();
    push(k);
  }
  const IndexPath& path() const { return path_; }
  IndexPath release() { return std::move(path_); }

private:
  const GridGraph& graph_;
  IndexPath path_;
  std::unordered_map<int, std::size_t> position_;
};
}  // namespace

IndexPath toCellPath(const GridGraph& graph, const ompl::geometric::PathGeometric& path)
{
  LoopFreePath out(graph);
  const std::size_t n = path.getStateCount();
  auto valuesOf = [&path](std::size_t q) { return path.getState(q)->as<ob::RealVectorStateSpace::StateType>()->values; };
  auto indexOrThrow = [&graph](const world::Cell& c) {
    const int k = graph.indexOf(c);
    if (k < 0)
      throw std::invalid_argument("toCellPath: the path passes through cell " + cellText(c) + ", which is not in F");
    return k;
  };
  for (std::size_t q = 0; q < n; ++q)
  {
    const double* a = valuesOf(q);
    const double* b = valuesOf(q + 1 < n ? q + 1 : q);
    GridTraversal walk(graph.geometry(), a[0], a[1], b[0], b[1]);
    out.push(indexOrThrow(walk.cell()));
    // Staircase corners may only be replaced inside this segment, never across a vertex of the planner's path.
    std::size_t segment_begin = out.path().size() - 1;
    while (!walk.done())
    {
      walk.next();
      const int k = indexOrThrow(walk.cell());
      const IndexPath& p = out.path();
      const bool orthogonal_pair = !walk.diagonal() && p.size() >= segment_begin + 2 &&
                                   diagonalNeighbours(graph, p[p.size() - 2], k);
      if (orthogonal_pair && graph.stepAllowed(p[p.size() - 2], k))
        out.replaceBack(k);
      else
        out.push(k);
      segment_begin = std::min(segment_begin, out.path().size() - 1);  // a cut loop may shorten the path
    }
    if (!walk.reachedEnd() && graph.indexOf(walk.endCell()) >= 0)
      out.push(graph.indexOf(walk.endCell()));  // the segment ended on a cell boundary
  }
  return out.release();
}

bool isCellPath(const GridGraph& graph, const IndexPath& path)
{
  for (std::size_t q = 0; q < path.size(); ++q)
  {
    if (path[q] < 0 || path[q] >= static_cast<int>(graph.size()))
      return false;
    if (q > 0 && !graph.stepAllowed(path[q - 1], path[q]))
      return false;
  }
  return true;
}

}  // namespace planning
}  // namespace active_jammer_localization
