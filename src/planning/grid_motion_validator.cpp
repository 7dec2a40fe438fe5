// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_motion_validator.h"

#include <algorithm>

#include "active_jammer_localization/planning/grid_traversal.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

GridMotionValidator::GridMotionValidator(const ob::SpaceInformationPtr& si)
  : ob::MotionValidator(si), space_(&requireGridSpace(si, "GridMotionValidator"))
{
}

double GridMotionValidator::validFraction(const ob::State* s1, const ob::State* s2) const
{
  const GridGraph& graph = *space_->graph();
  const auto* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
  const auto* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
  GridTraversal walk(graph.geometry(), a[0], a[1], b[0], b[1]);
  if (graph.indexOf(walk.cell()) < 0)
    return 0.0;
  while (!walk.done())
  {
    const world::Cell from = walk.cell();
    const double t = walk.next();
    // Through a cell corner: a diagonal step, allowed only if both orthogonal cells are in F (no corner cutting).
    if (walk.diagonal() && (graph.indexOf(world::Cell{from.i + walk.stepI(), from.j}) < 0 ||
                            graph.indexOf(world::Cell{from.i, from.j + walk.stepJ()}) < 0))
      return t;
    if (graph.indexOf(walk.cell()) < 0)
      return t;
  }
  // Rounding may stop the walk one boundary short of the end cell: the segment is valid up to there.
  return graph.indexOf(walk.endCell()) >= 0 ? 1.0 : 1.0 - 1e-9;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const
{
  const bool ok = validFraction(s1, s2) >= 1.0;
  if (ok)
    ++valid_;
  else
    ++invalid_;
  return ok;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& last_valid) const
{
  const double f = validFraction(s1, s2);
  if (f >= 1.0)
  {
    ++valid_;
    return true;
  }
  ++invalid_;
  // Step back a little from the first invalid cell's boundary so the reported state is inside F.
  const double t = std::max(0.0, f - 1e-6);
  last_valid.second = t;
  if (last_valid.first != nullptr)
    si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
  return false;
}

}  // namespace planning
}  // namespace active_jammer_localization
