// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/sampling_strategy.h"

#include <cmath>
#include <stdexcept>

#include "active_jammer_localization/planning/aucb_strategy.h"
#include "active_jammer_localization/planning/random_iid_strategy.h"
#include "active_jammer_localization/planning/random_motion_strategy.h"

namespace active_jammer_localization
{
namespace planning
{
namespace
{
void checkMeasurements(int m)
{
  if (m < 1)
    throw std::invalid_argument("sampling strategy: measurements (b_n) must be >= 1, got " + std::to_string(m));
}

void checkBudget(double b)
{
  if (std::isnan(b) || b < 0.0)
    throw std::invalid_argument("sampling strategy: budget_steps (delta) must be >= 0 or inf, got " +
                                std::to_string(b));
}
}  // namespace

SamplingStrategy::SamplingStrategy(const StrategyParams& params) : params_(params)
{
  checkMeasurements(params.measurements);
  checkBudget(params.budget_steps);
  if (params.connectivity != 4 && params.connectivity != 8)
    throw std::invalid_argument("sampling strategy: connectivity must be 4 or 8, got " +
                                std::to_string(params.connectivity));
}

StrategyResult SamplingStrategy::next(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition,
                                      std::mt19937& rng, const StrategyRequest& request)
{
  const int n = static_cast<int>(feasible.size());
  if (agent < 0 || agent >= n)
    throw std::invalid_argument(name() + ": agent F index " + std::to_string(agent) + " is not in F (|F| = " +
                                std::to_string(n) + ")");
  const int measurements = request.measurements.value_or(params_.measurements);
  checkMeasurements(measurements);
  const double budget = request.budget_steps.value_or(params_.budget_steps);
  checkBudget(budget);
  if (needsAcquisition())
  {
    if (acquisition.size() != n)
      throw std::invalid_argument(name() + ": acquisition has " + std::to_string(acquisition.size()) +
                                  " values, the feasible set has " + std::to_string(n) + " cells");
    if (!acquisition.allFinite())
      throw std::invalid_argument(name() + ": acquisition map has non-finite values");
  }

  StrategyResult out;
  plan(feasible, agent, acquisition, rng, request.target, measurements, budget, out);
  out.path_cells.reserve(out.path.size());
  for (int k : out.path)
    out.path_cells.push_back(feasible.cell(k));
  for (int k : out.waypoints)
    out.waypoint_cells.push_back(feasible.cell(k));
  out.agent_cell = feasible.cell(out.agent);
  if (log_ != nullptr && !out.message.empty())
    *log_ << name() << ": " << statusName(out.status) << ": " << out.message << '\n';
  return out;
}

std::vector<std::string> samplingStrategyNames()
{
  return {"aucb", "aucb_inf", "rm", "ris"};
}

SamplingStrategyPtr makeSamplingStrategy(const std::string& name, const StrategyParams& params)
{
  if (name == "aucb")
    return std::make_unique<AucbStrategy>(params, false);
  if (name == "aucb_inf")
    return std::make_unique<AucbStrategy>(params, true);
  if (name == "rm")
    return std::make_unique<RandomMotionStrategy>(params);
  if (name == "ris")
    return std::make_unique<RandomIidStrategy>(params);
  throw std::invalid_argument("unknown sampling strategy '" + name + "' (known: aucb, aucb_inf, rm, ris)");
}

}  // namespace planning
}  // namespace active_jammer_localization
