// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/feasible_cell_state_sampler.h"

#include <algorithm>

#include "active_jammer_localization/planning/grid_state_space.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;

FeasibleCellStateSampler::FeasibleCellStateSampler(const GridStateSpace* space)
  : ob::StateSampler(space), grid_space_(space)
{
}

void FeasibleCellStateSampler::sampleUniform(ob::State* state)
{
  const GridGraph& graph = *grid_space_->graph();
  const int k = rng_.uniformInt(0, static_cast<int>(graph.size()) - 1);
  const double res = graph.resolution();
  auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  // Anywhere inside the cell: continuous planners are not tied to cell centres.
  v[0] = graph.centerX(k) + res * (rng_.uniform01() - 0.5);
  v[1] = graph.centerY(k) + res * (rng_.uniform01() - 0.5);
}

void FeasibleCellStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance)
{
  const ob::RealVectorBounds& bounds = grid_space_->getBounds();
  const auto* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
  auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (unsigned d = 0; d < 2; ++d)
    v[d] = rng_.uniformReal(std::max(bounds.low[d], c[d] - distance), std::min(bounds.high[d], c[d] + distance));
}

void FeasibleCellStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev)
{
  const ob::RealVectorBounds& bounds = grid_space_->getBounds();
  const auto* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
  auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (unsigned d = 0; d < 2; ++d)
    v[d] = std::min(bounds.high[d], std::max(bounds.low[d], rng_.gaussian(c[d], std_dev)));
}

}  // namespace planning
}  // namespace active_jammer_localization
