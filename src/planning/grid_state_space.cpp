// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_state_space.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "active_jammer_localization/planning/feasible_cell_state_sampler.h"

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

ob::StateSamplerPtr GridStateSpace::allocDefaultStateSampler() const
{
  return std::make_shared<FeasibleCellStateSampler>(this);
}

const GridStateSpace* gridSpaceOf(const ob::SpaceInformationPtr& si)
{
  return si ? dynamic_cast<const GridStateSpace*>(si->getStateSpace().get()) : nullptr;
}

const GridStateSpace& requireGridSpace(const ob::SpaceInformationPtr& si, const char* who)
{
  const GridStateSpace* s = gridSpaceOf(si);
  if (s == nullptr)
    throw std::invalid_argument(std::string(who) +
                                ": needs a SpaceInformation over a GridStateSpace (see makeGridSpaceInformation)");
  return *s;
}

}  // namespace planning
}  // namespace active_jammer_localization
