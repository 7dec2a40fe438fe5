// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_MOTION_STRATEGY_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_MOTION_STRATEGY_H

#include "active_jammer_localization/planning/sampling_strategy.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief RM baseline (paper Sec. 4): a random walk of delta steps along the four cardinal directions inside F.
 *
 * Each step picks uniformly among the 4-neighbours that are in F (a blocked direction is redrawn, so the walk never
 * waits while a move exists; a cell without 4-neighbours in F stays put). The b_n readings are spread along the walk
 * like A-UCB*'s waypoints (subsampleWaypoints: uniform by step index, the last at the walk's end). Ignores the
 * acquisition. delta must be finite.
 */
class RandomMotionStrategy : public SamplingStrategy
{
public:
  /** @throw std::invalid_argument when params.budget_steps is not finite or < 1 */
  explicit RandomMotionStrategy(const StrategyParams& params);
  std::string name() const override { return "rm"; }
  bool needsAcquisition() const override { return false; }

protected:
  void plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition, std::mt19937& rng,
            const std::optional<world::Cell>& target, int measurements, double budget_steps,
            StrategyResult& out) override;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_RANDOM_MOTION_STRATEGY_H
