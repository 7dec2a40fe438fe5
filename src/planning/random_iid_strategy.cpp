// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/random_iid_strategy.h"

namespace active_jammer_localization
{
namespace planning
{
RandomIidStrategy::RandomIidStrategy(const StrategyParams& params) : SamplingStrategy(params)
{
}

void RandomIidStrategy::plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& /*acquisition*/,
                             std::mt19937& rng, const std::optional<world::Cell>& /*target*/, int measurements,
                             double /*budget_steps*/, StrategyResult& out)
{
  std::uniform_int_distribution<int> pick(0, static_cast<int>(feasible.size()) - 1);
  out.waypoints.clear();
  for (int m = 0; m < measurements; ++m)
    out.waypoints.push_back(pick(rng));
  // No motion: the agent's cell is unchanged; the readings come from the drawn cells (paper's RIS baseline).
  out.path = {agent};
  out.agent = agent;
  out.length_m = 0.0;
}

}  // namespace planning
}  // namespace active_jammer_localization
