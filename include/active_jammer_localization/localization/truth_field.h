// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TRUTH_FIELD_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TRUTH_FIELD_H

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace localization
{
/**
 * @brief Ground truth of an evaluation trial: the scenario's field.csv on F and the reading simulator
 *        y = max(f, floor) + N(0, sigma^2) (SCENARIO_FORMAT.md), with the noise drawn from the caller's generator.
 *
 * A small adapter of the evaluation (the field module offers the same for the ROS simulator); it keeps the
 * evaluation's noise stream explicit so that every method of a trial gets the same sequence of draws.
 */
class TruthField
{
public:
  /**
   * @brief Read field.csv of the world's scenario.
   * @param[in] noise_variance_db2 sigma^2 [dB^2]; <= 0 = the scenario's measurement.noise_variance
   * @throw world::ScenarioError when the scenario has no field or no jammer, or the file is malformed; F cells
   *        holding NaN become the floor (or the lowest finite value) and are counted in nanCellsInF()
   */
  TruthField(const world::WorldModel& world, double noise_variance_db2 = 0.0);

  /** @brief True field on F index k [dBm]. */
  double value(int k) const { return values_[k]; }
  const std::vector<double>& values() const { return values_; }
  /** @brief One noisy reading at F index k [dBm]. */
  double sample(int k, std::mt19937& rng) const;

  double noiseVariance() const { return noise_variance_; }
  std::optional<double> floor() const { return floor_; }
  /** @brief True jammer position in the map frame [m]. */
  double jammerX() const { return jammer_x_; }
  double jammerY() const { return jammer_y_; }
  /** @brief F index of the field's maximum over F. */
  int argmax() const { return argmax_; }
  int nanCellsInF() const { return nan_cells_; }

private:
  std::vector<double> values_;
  double noise_variance_ = 2.5;
  std::optional<double> floor_;
  double jammer_x_ = 0.0;
  double jammer_y_ = 0.0;
  int argmax_ = -1;
  int nan_cells_ = 0;
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_TRUTH_FIELD_H
