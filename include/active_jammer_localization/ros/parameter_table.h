// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_PARAMETER_TABLE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_PARAMETER_TABLE_H

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace active_jammer_localization
{
/** @brief The nodes whose private (~) parameters the table describes; a spec lists the nodes that read it. */
enum NodeFlag : unsigned
{
  kGpMapper = 1u << 0,
  kAucbPlanner = 1u << 1,
  kMapPublisher = 1u << 2,
  kFieldSimulator = 1u << 3,
  kAgentSimulator = 1u << 4,
  kCrowdSimulator = 1u << 5,
  kLatencyProbe = 1u << 6,
  kReadingStreamer = 1u << 7,
};

/** @brief The node name of one NodeFlag ("gp_mapper", ...; its config file is config/<name>.yaml when it has one). */
const char* nodeName(unsigned node);

/** @brief Value type of a parameter. */
enum class ParamType
{
  kBool,
  kInt,
  kDouble,
  kString
};

using ParamValue = std::variant<bool, int, double, std::string>;

/** @brief "true", "3", "0.5", ".inf", "text": how a value is written in YAML. */
std::string formatParamValue(const ParamValue& value);

/**
 * @brief One private parameter: key, type, default, range, meaning, and the nodes that read it.
 *
 * Three kinds of keys: with a default (absent = the default), required (no default, the node stops without it) and
 * optional (absent is a value of its own, e.g. "the scenario's frame"; YAML cannot say null to the parameter server,
 * so leave the key out). gp_mapper's profile keys default to the value of its `profile` (default_value is the best
 * profile's).
 */
struct ParamSpec
{
  std::string key;
  ParamType type = ParamType::kString;
  unsigned nodes = 0;                       //!< NodeFlag bits
  std::optional<ParamValue> default_value;  //!< absent for required and optional keys
  bool required = false;
  bool profile = false;                     //!< gp_mapper: absent = the profile's value
  double min = -std::numeric_limits<double>::infinity();  //!< numeric range [min, max] (min excluded: min_open)
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool allow_inf = false;                   //!< a double may be .inf (e.g. an unlimited budget)
  /** @brief A string that may also be a YAML list of strings; read as the names joined with ",". */
  bool list = false;
  std::vector<std::string> choices;         //!< allowed values (strings, or ints written as text); empty = any
  std::string unit;                         //!< e.g. "m", "s", "dB^2"; empty for dimensionless
  std::string doc;                          //!< meaning; for an optional key what absence means

  /** @brief Range in words, e.g. "> 0", ">= 1 or .inf", "one of: aucb, rm", "" (any). */
  std::string rangeText() const;
  /** @brief The default in words: its YAML value, "required", "absent: <doc>" or "profile (best: 10)". */
  std::string defaultText() const;
};

/** @brief Every parameter of every node, one spec per (key, node). */
const std::vector<ParamSpec>& parameterTable();

/** @brief The spec node reads under key, or nullptr. */
const ParamSpec* findParamSpec(const std::string& key, unsigned node);

/** @brief The specs of one node, in table order. */
std::vector<const ParamSpec*> nodeParamSpecs(unsigned node);

/**
 * @brief Keys under a node's private namespace that the node does not read, each with the closest known key.
 * @param[in] names full parameter names (ros::NodeHandle::getParamNames)
 * @param[in] ns the node's private namespace, e.g. "/gp_mapper"
 * @return (key below ns, closest key of the node or "" when none is close)
 */
std::vector<std::pair<std::string, std::string>> unknownParamKeys(const std::vector<std::string>& names,
                                                                  const std::string& ns, unsigned node);

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_PARAMETER_TABLE_H
