// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_H

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace world
{
/** @brief How readings are taken in a scenario. */
struct MeasurementSpec
{
  double receiver_height = 1.5;      //!< above local ground [m]
  double noise_variance = 2.5;       //!< additive Gaussian noise on each reading [dB^2]
  std::optional<double> floor_dbm;   //!< receiver noise floor [dBm]; absent = no floor
};

/**
 * @brief The map the robot knows, from an `ajl-scenario/1` scenario.yaml (SCENARIO_FORMAT.md), paths resolved to
 *        absolute: grid, frame, building model, heights and the measurement spec.
 *
 * The ground truth of the same file (`jammer` / `jammers`, `field`) is not here: field::GroundTruth reads it, and
 * only simulators and metrics take that type (DESIGN.md), so the localizer cannot read the answer.
 */
struct Scenario
{
  std::string file;              //!< absolute path of the scenario.yaml
  std::string directory;         //!< absolute directory of scenario.yaml
  std::string name;
  std::string frame_id = "map";
  GridGeometry grid;
  std::string buildings_path;    //!< absolute path or empty
  std::string heights_path;      //!< absolute path or empty
  std::optional<std::array<double, 2>> geo_origin;  //!< [lat, lon] in degrees, for .osm buildings
  MeasurementSpec measurement;
  std::string source;
  std::vector<std::string> warnings;  //!< e.g. unknown keys, ignored
};

/**
 * @brief Malformed or inconsistent scenario input. what() names the file and the key and/or line, e.g.
 *        "/data/s/heights.csv:17: expected 3 columns, got 2".
 */
class ScenarioError : public std::runtime_error
{
public:
  explicit ScenarioError(const std::string& message) : std::runtime_error(message) {}
};

/**
 * @brief Read an `ajl-scenario/1` scenario.yaml (SCENARIO_FORMAT.md).
 *
 * Only the YAML is parsed here; rasters and meshes are read by WorldModel. Referenced files must exist.
 * Unknown keys are ignored and listed in Scenario::warnings; the ground-truth keys (`jammer`, `jammers`, `field`)
 * are skipped without a warning (field::GroundTruth reads them).
 * @param[in] dir_or_yaml scenario directory (containing scenario.yaml) or the path of the YAML file itself
 * @return the scenario with all paths made absolute
 * @throw ScenarioError on a missing file, malformed YAML, a wrong `format`, a missing required key or a
 *        value of the wrong type/range (message names file, key and line)
 */
Scenario loadScenario(const std::string& dir_or_yaml);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_H
