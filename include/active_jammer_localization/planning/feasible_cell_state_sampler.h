// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_STATE_SAMPLER_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_STATE_SAMPLER_H

#include <ompl/base/StateSampler.h>

namespace active_jammer_localization
{
namespace planning
{
class GridStateSpace;

/**
 * @brief State sampler of GridStateSpace: sampleUniform() draws a cell of F uniformly, then a point uniformly inside
 *        it, so every uniform sample is a valid state; sampleUniformNear() and sampleGaussian() perturb a state within
 *        the grid bounds like OMPL's RealVectorStateSampler (those samples may land outside F; planners check).
 *
 * Random numbers come from OMPL's RNG (ompl::RNG::setSeed() makes them repeatable).
 */
class FeasibleCellStateSampler : public ompl::base::StateSampler
{
public:
  explicit FeasibleCellStateSampler(const GridStateSpace* space);

  void sampleUniform(ompl::base::State* state) override;
  /** @param[in] distance half-width of the box around near [m] */
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  /** @param[in] std_dev standard deviation per coordinate [m] */
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double std_dev) override;

private:
  const GridStateSpace* grid_space_;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_FEASIBLE_CELL_STATE_SAMPLER_H
