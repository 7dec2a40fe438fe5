// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_YAML_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_YAML_H

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief One open `ajl-scenario/1` scenario.yaml and typed readers whose errors name the file, the key and the line.
 *
 * Shared by the two readers of the same file: world::loadScenario (the map the robot knows) and
 * field::GroundTruth (jammers and true field, for simulators and metrics only).
 */
class ScenarioYaml
{
public:
  /**
   * @param[in] dir_or_yaml scenario directory (containing scenario.yaml) or the YAML file itself
   * @throw ScenarioError on a missing file, malformed YAML, a top level that is not a mapping, or a missing or
   *        wrong `format`
   */
  explicit ScenarioYaml(const std::string& dir_or_yaml);

  const YAML::Node& root() const { return root_; }
  /** @brief Absolute, normalised path of the YAML file. */
  const std::string& file() const { return file_; }
  /** @brief Absolute directory of the YAML file. */
  std::string directory() const;

  /** @brief Throw ScenarioError "<file>:<line>: key '<key>': <what>" (line of node when it has one). */
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& what) const;
  /** @brief A finite number. @throw ScenarioError naming file, key and line */
  double readDouble(const YAML::Node& node, const std::string& key) const;
  /** @brief A scalar as text. @throw ScenarioError naming file, key and line */
  std::string readString(const YAML::Node& node, const std::string& key) const;
  /** @brief A list of exactly n finite numbers. @throw ScenarioError naming file, key (and index) and line */
  std::vector<double> readList(const YAML::Node& node, const std::string& key, std::size_t n) const;
  /** @brief A path relative to the YAML's directory (or absolute) of a file that exists, made absolute.
   *  @throw ScenarioError naming file, key and line on an empty path or a missing file */
  std::string resolvePath(const YAML::Node& node, const std::string& key) const;
  /** @brief Append "<file>:<line>: unknown key '<prefix><key>' ignored" for each key of map not in known. */
  void warnUnknown(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& known,
                   std::vector<std::string>& warnings) const;

private:
  std::string file_;
  YAML::Node root_;
};

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_SCENARIO_YAML_H
