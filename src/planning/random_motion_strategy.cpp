// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/random_motion_strategy.h"

#include <cmath>
#include <stdexcept>

#include "active_jammer_localization/planning/path_budget.h"

namespace active_jammer_localization
{
namespace planning
{
RandomMotionStrategy::RandomMotionStrategy(const StrategyParams& params) : SamplingStrategy(params)
{
  if (!std::isfinite(params.budget_steps) || params.budget_steps < 1.0)
    throw std::invalid_argument("rm: budget_steps (walk length delta) must be finite and >= 1, got " +
                                std::to_string(params.budget_steps));
}

void RandomMotionStrategy::plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& /*acquisition*/,
                                std::mt19937& rng, const std::optional<world::Cell>& /*target*/, int measurements,
                                double budget_steps, StrategyResult& out)
{
  if (!std::isfinite(budget_steps))
    throw std::invalid_argument("rm: an infinite walk length (budget_steps = inf) is not possible");
  static const int kDir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const long steps = static_cast<long>(std::floor(budget_steps));
  out.path.clear();
  out.path.reserve(static_cast<std::size_t>(steps) + 1);
  out.path.push_back(agent);
  int cur = agent;
  for (long s = 0; s < steps; ++s)
  {
    // Uniform over the cardinal moves that stay in F (redrawing blocked directions).
    int options[4];
    int count = 0;
    const world::Cell c = feasible.cell(cur);
    for (const auto& d : kDir)
    {
      const int nb = feasible.indexOf(world::Cell{c.i + d[0], c.j + d[1]});
      if (nb >= 0)
        options[count++] = nb;
    }
    if (count == 0)
    {
      out.status = PlanStatus::kNoMotion;
      out.message = "the agent cell has no 4-neighbour in F; staying";
      break;
    }
    cur = options[std::uniform_int_distribution<int>(0, count - 1)(rng)];
    out.path.push_back(cur);
  }
  out.waypoints = subsampleWaypoints(out.path, measurements);
  out.agent = out.path.back();
  const double res = feasible.geometry().resolution;
  out.length_m = static_cast<double>(out.path.size() - 1) * res;
}

}  // namespace planning
}  // namespace active_jammer_localization
