// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_GROUND_TRUTH_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_GROUND_TRUTH_H

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "active_jammer_localization/field/field_map.h"

namespace active_jammer_localization
{
namespace world
{
class WorldModel;
}

namespace field
{
/** @brief One true jammer of a scenario (`jammer:` or an item of `jammers:`, SCENARIO_FORMAT.md). */
struct Jammer
{
  std::array<double, 3> position{{0.0, 0.0, 0.0}};  //!< map frame [m]; z includes ground elevation
  double tx_power_dbm = 30.0;                         //!< [dBm]
  double frequency_hz = 1575.42e6;                    //!< [Hz], GPS L1 by default
};

/**
 * @brief The ground truth of a scenario: its jammers and the true received-power field.
 *
 * Read from the same scenario.yaml as world::Scenario, but apart from it: the map the robot knows never holds the
 * answer, and only simulators (this module) and metrics (the evaluation) take this type. The localization, gp,
 * acquisition and planning modules cannot include it (CMake refuses to configure if one does).
 */
class GroundTruth
{
public:
  GroundTruth() = default;

  /**
   * @brief Read the ground-truth keys of a scenario.yaml: `jammer` (one mapping) or `jammers` (a list of such
   *        mappings, possibly empty), and `field`. No raster is read.
   * @param[in] dir_or_yaml scenario directory or its YAML file
   * @throw world::ScenarioError naming file, key (e.g. `jammers[1].position`) and line on a malformed jammer, both
   *        `jammer` and `jammers`, or a `field` file that does not exist
   */
  static GroundTruth read(const std::string& dir_or_yaml);

  /**
   * @brief read() the world's scenario.yaml, then its field (when it has one) onto the world's grid and obstacles.
   * @param[in] world the loaded map of the same scenario
   * @param[in] nan_in_free what to do with NaN in a free cell of field.csv (FieldMap::load)
   * @throw world::ScenarioError as read() and FieldMap::load
   */
  static GroundTruth load(const world::WorldModel& world, NanInFree nan_in_free = NanInFree::kReject);

  /** @brief The scenario.yaml it was read from. */
  const std::string& file() const { return file_; }
  /** @brief The true jammers; empty without `jammer`/`jammers`, or with `jammers: []`. */
  const std::vector<Jammer>& jammers() const { return jammers_; }
  /** @brief True when the scenario names its jammers (`jammer`, or `jammers`, even empty). */
  bool declaresJammers() const { return declares_jammers_; }
  /**
   * @brief The first jammer, for single-jammer users (the built-in propagation model).
   * @throw world::ScenarioError naming the file and key `jammer` when there is none
   */
  const Jammer& firstJammer() const;

  /** @brief Absolute path of field.csv; empty when the scenario has no `field`. */
  const std::string& fieldPath() const { return field_path_; }
  /** @brief True when load() read a field raster. */
  bool hasField() const { return field_ != nullptr; }
  /**
   * @brief The true field on the world's grid (shared, immutable).
   * @throw world::ScenarioError naming the file and key `field` when the scenario has none (or read() was used)
   */
  const FieldMapConstPtr& field() const;

  /** @brief Unknown keys inside the jammer mappings ("<file>:<line>: unknown key 'jammer.x' ignored"). */
  const std::vector<std::string>& warnings() const { return warnings_; }

private:
  std::string file_;
  std::vector<Jammer> jammers_;
  bool declares_jammers_ = false;
  std::string field_path_;
  FieldMapConstPtr field_;
  std::vector<std::string> warnings_;
};

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_GROUND_TRUTH_H
