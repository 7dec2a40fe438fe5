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
/** @brief Ground-truth jammer of a scenario (used only for simulation and metrics). */
struct JammerSpec
{
  std::array<double, 3> position{{0.0, 0.0, 0.0}};  //!< map frame [m]; z includes ground elevation
  double tx_power_dbm = 30.0;                         //!< [dBm]
  double frequency_hz = 1575.42e6;                    //!< [Hz], GPS L1 by default
};

/** @brief How readings are taken in a scenario. */
struct MeasurementSpec
{
  double receiver_height = 1.5;      //!< above local ground [m]
  double noise_variance = 2.5;       //!< additive Gaussian noise on each reading [dB^2]
  std::optional<double> floor_dbm;   //!< receiver noise floor [dBm]; absent = no floor
};

/**
 * @brief Contents of an `ajl-scenario/1` scenario.yaml (SCENARIO_FORMAT.md), paths resolved to absolute.
 */
struct Scenario
{
  std::string directory;         //!< absolute directory of scenario.yaml
  std::string name;
  std::string frame_id = "map";
  GridGeometry grid;
  std::string buildings_path;    //!< absolute path or empty
  std::string heights_path;      //!< absolute path or empty
  std::string field_path;        //!< absolute path or empty
  std::optional<std::array<double, 2>> geo_origin;  //!< [lat, lon] in degrees, for .osm buildings
  std::optional<JammerSpec> jammer;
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
 * Unknown keys are ignored and listed in Scenario::warnings.
 * @param[in] dir_or_yaml scenario directory (containing scenario.yaml) or the path of the YAML file itself
 * @return the scenario with all paths made absolute
 * @throw ScenarioError on a missing file, malformed YAML, a wrong `format`, a missing required key or a
 *        value of the wrong type/range (message names file, key and line)
 */
Scenario loadScenario(const std::string& dir_or_yaml);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_H
