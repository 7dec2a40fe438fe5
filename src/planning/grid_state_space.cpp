// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_state_space.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

namespace
{
const GridGraph& checkedGraph(const GridGraphConstPtr& graph)
{
  if (!graph)
    throw std::invalid_argument("GridStateSpace: null GridGraph");
  if (graph->size() == 0)
    throw std::invalid_argument("GridStateSpace: the feasible set is empty");
  return *graph;
}

const GridStateSpace& checkedSpace(const ob::SpaceInformationPtr& si, const char* who)
{
  const GridStateSpace* s = gridSpaceOf(si);
  if (s == nullptr)
    throw std::invalid_argument(std::string(who) + ": the state space is not a GridStateSpace");
  return *s;
}
}  // namespace

GridStateSpace::GridStateSpace(GridGraphConstPtr graph) : ob::RealVectorStateSpace(2), graph_(std::move(graph))
{
  const world::GridGeometry& g = checkedGraph(graph_).geometry();
  setName("GridStateSpace");
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x);
  bounds.setHigh(0, g.origin_x + g.width());
  bounds.setLow(1, g.origin_y);
  bounds.setHigh(1, g.origin_y + g.height());
  setBounds(bounds);
  // Interpolated checks (discrete motion validators, cost interpolation) every quarter cell.
  setLongestValidSegmentFraction(0.25 * g.resolution / std::hypot(g.width(), g.height()));
}

world::Cell GridStateSpace::cellOf(const ob::State* s) const
{
  const auto* v = s->as<StateType>()->values;
  return graph_->geometry().cellAt(v[0], v[1]);
}

int GridStateSpace::indexOf(const ob::State* s) const
{
  return graph_->indexOf(cellOf(s));
}

void GridStateSpace::setIndex(ob::State* s, int k) const
{
  auto* v = s->as<StateType>()->values;
  v[0] = graph_->centerX(k);
  v[1] = graph_->centerY(k);
}

void GridStateSpace::setCell(ob::State* s, const world::Cell& c) const
{
  auto* v = s->as<StateType>()->values;
  v[0] = graph_->geometry().centerX(c.i);
  v[1] = graph_->geometry().centerY(c.j);
}

const GridStateSpace* gridSpaceOf(const ob::SpaceInformationPtr& si)
{
  return si ? dynamic_cast<const GridStateSpace*>(si->getStateSpace().get()) : nullptr;
}

FeasibleCellValidityChecker::FeasibleCellValidityChecker(const ob::SpaceInformationPtr& si)
  : ob::StateValidityChecker(si), space_(&checkedSpace(si, "FeasibleCellValidityChecker"))
{
}

bool FeasibleCellValidityChecker::isValid(const ob::State* state) const
{
  return space_->indexOf(state) >= 0;
}

GridMotionValidator::GridMotionValidator(const ob::SpaceInformationPtr& si)
  : ob::MotionValidator(si), space_(&checkedSpace(si, "GridMotionValidator"))
{
}

double GridMotionValidator::validFraction(const ob::State* s1, const ob::State* s2) const
{
  const GridGraph& graph = *space_->graph();
  const world::GridGeometry& g = graph.geometry();
  const auto* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
  const auto* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
  // Work in cell units; walk the cells the segment touches (Amanatides & Woo traversal).
  const double u1 = (a[0] - g.origin_x) / g.resolution;
  const double v1 = (a[1] - g.origin_y) / g.resolution;
  const double u2 = (b[0] - g.origin_x) / g.resolution;
  const double v2 = (b[1] - g.origin_y) / g.resolution;
  int ci = static_cast<int>(std::floor(u1));
  int cj = static_cast<int>(std::floor(v1));
  const int ei = static_cast<int>(std::floor(u2));
  const int ej = static_cast<int>(std::floor(v2));
  if (graph.indexOf(world::Cell{ci, cj}) < 0)
    return 0.0;
  const double du = u2 - u1;
  const double dv = v2 - v1;
  const int si = du > 0 ? 1 : (du < 0 ? -1 : 0);
  const int sj = dv > 0 ? 1 : (dv < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  double t_max_u = si > 0 ? (ci + 1 - u1) / du : (si < 0 ? (u1 - ci) / -du : inf);
  double t_max_v = sj > 0 ? (cj + 1 - v1) / dv : (sj < 0 ? (v1 - cj) / -dv : inf);
  const double t_delta_u = si != 0 ? 1.0 / std::abs(du) : inf;
  const double t_delta_v = sj != 0 ? 1.0 / std::abs(dv) : inf;
  constexpr double kCornerTol = 1e-9;
  while (ci != ei || cj != ej)
  {
    double t;
    if (t_max_u > 1.0 + kCornerTol && t_max_v > 1.0 + kCornerTol)
      break;  // rounding: the end cell was not hit exactly; checked below
    if (std::abs(t_max_u - t_max_v) <= kCornerTol)
    {
      // Through a cell corner: a diagonal step, allowed only if both orthogonal cells are in F (no corner cutting).
      t = t_max_u;
      if (graph.indexOf(world::Cell{ci + si, cj}) < 0 || graph.indexOf(world::Cell{ci, cj + sj}) < 0)
        return t;
      ci += si;
      cj += sj;
      t_max_u += t_delta_u;
      t_max_v += t_delta_v;
    }
    else if (t_max_u < t_max_v)
    {
      t = t_max_u;
      ci += si;
      t_max_u += t_delta_u;
    }
    else
    {
      t = t_max_v;
      cj += sj;
      t_max_v += t_delta_v;
    }
    if (graph.indexOf(world::Cell{ci, cj}) < 0)
      return t;
  }
  return graph.indexOf(world::Cell{ei, ej}) >= 0 ? 1.0 : 1.0 - kCornerTol;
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

ob::SpaceInformationPtr makeGridSpaceInformation(GridGraphConstPtr graph)
{
  auto space = std::make_shared<GridStateSpace>(std::move(graph));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FeasibleCellValidityChecker>(si));
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si));
  si->setup();
  return si;
}

ob::SpaceInformationPtr makeGridSpaceInformation(const world::FeasibleSet& feasible)
{
  return makeGridSpaceInformation(std::make_shared<const GridGraph>(feasible));
}

}  // namespace planning
}  // namespace active_jammer_localization
