// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_IID_STRATEGY_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_IID_STRATEGY_H

#include "active_jammer_localization/planning/sampling_strategy.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief RIS baseline (paper Sec. 4): b_n cells drawn i.i.d. uniformly from F (with replacement), no motion.
 *
 * The agent does not move: path = {agent}, agent unchanged, length 0; waypoints are the drawn cells.
 * Ignores the acquisition and delta.
 */
class RandomIidStrategy : public SamplingStrategy
{
public:
  explicit RandomIidStrategy(const StrategyParams& params);
  std::string name() const override { return "ris"; }
  bool needsAcquisition() const override { return false; }

protected:
  void plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition, std::mt19937& rng,
            const std::optional<world::Cell>& target, int measurements, double budget_steps,
            StrategyResult& out) override;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_IID_STRATEGY_H
