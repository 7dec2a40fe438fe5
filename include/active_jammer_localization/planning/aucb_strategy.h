// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STRATEGY_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STRATEGY_H

#include <cstddef>
#include <memory>

#include "active_jammer_localization/planning/grid_path_planner.h"
#include "active_jammer_localization/planning/sampling_strategy.h"

namespace active_jammer_localization
{
namespace planning
{
/**
 * @brief A-UCB* sampling (paper Sec. 3.3): plan to the target (default the acquisition argmax over F) through
 *        ompl::base::Planner::solve() with an AcquisitionCostObjective (GridPathPlanner; AUCBStar, or the sampling
 *        planner of StrategyParams::planner), cut the cell path at delta steps, measure at b_n uniform waypoints, end
 *        at the cut end.
 *
 * Degenerate targets: target == agent cell re-targets to the best other cell of F (kTargetIsStart), a target outside
 * F is snapped to the nearest F cell (kTargetOutsideF); each sets message. A planner that does not reach the goal
 * (a sampling planner out of time) gives its approximate path (kTimeout), or none (the agent stays). The planner
 * (graph + buffers) is built on first use and rebuilt only when a different FeasibleSet (address, size or grid size)
 * is passed.
 */
class AucbStrategy : public SamplingStrategy
{
public:
  /**
   * @param[in] unlimited true for "aucb_inf" (delta = inf regardless of params.budget_steps)
   * @throw std::invalid_argument on invalid lambdas, an unknown params.planner or a non-positive time limit
   */
  explicit AucbStrategy(const StrategyParams& params, bool unlimited = false);

  std::string name() const override { return unlimited_ ? "aucb_inf" : "aucb"; }
  bool needsAcquisition() const override { return true; }
  /** @brief The planner, or nullptr before the first next(). */
  GridPathPlanner* planner() { return planner_.get(); }

protected:
  void plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition, std::mt19937& rng,
            const std::optional<world::Cell>& target, int measurements, double budget_steps,
            StrategyResult& out) override;

private:
  void bind(const world::FeasibleSet& feasible);

  bool unlimited_;
  std::unique_ptr<GridPathPlanner> planner_;
  const world::FeasibleSet* bound_ = nullptr;
  std::size_t bound_size_ = 0;
  int bound_nx_ = 0;
  int bound_ny_ = 0;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STRATEGY_H
