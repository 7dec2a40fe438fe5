// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_SCENARIO_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_SCENARIO_H

#include <memory>
#include <optional>
#include <string>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief A scenario as the evaluation uses it: the map the localizer gets, the ground truth the metrics see and
 *        the reading simulator on the true field. Shared read-only by all trials (not copyable: the localizers
 *        hold references to the world).
 */
struct EvalScenario
{
  std::string name;          //!< label in the results (the scenario's name, made unique by the caller)
  world::WorldModel world;   //!< the map the robot knows (no octree: the evaluation never needs it)
  field::GroundTruth truth;  //!< jammers and field
  std::unique_ptr<field::MeasurementSimulator> simulator;  //!< y = max(f, floor) + N(0, sigma^2) on truth's field

  EvalScenario() = default;
  EvalScenario(const EvalScenario&) = delete;
  EvalScenario& operator=(const EvalScenario&) = delete;

  /**
   * @brief Load a scenario for evaluation. NaN field values in free cells read as the floor (counted in
   *        truth.field()->filledCells()).
   * @param[in] dir scenario directory or scenario.yaml
   * @param[in] noise_variance_db2 simulated noise sigma^2 [dB^2], > 0; absent = the scenario's measurement.noise_variance
   * @throw world::ScenarioError (naming file and key) on a malformed scenario or one without `field` or without
   *        `jammer`/`jammers`
   */
  static std::unique_ptr<EvalScenario> load(const std::string& dir,
                                             const std::optional<double>& noise_variance_db2);
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_SCENARIO_H
