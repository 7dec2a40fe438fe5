// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_PARAM_READER_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_PARAM_READER_H

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cstddef>
#include <optional>
#include <string>

#include "active_jammer_localization/ros/parameter_table.h"

namespace active_jammer_localization
{
/**
 * @brief Check one value from the parameter server against its spec and convert it.
 *
 * Doubles accept ints and, where the spec allows it, .inf (YAML) or the string "inf"; ints must be integers; strings
 * must not be empty (leave an optional key out instead). Ranges and choices are checked.
 * @param[in] name the full parameter name, for the message
 * @throw std::invalid_argument naming the parameter, what it must be and what it got
 */
ParamValue convertParamValue(const ParamSpec& spec, const XmlRpc::XmlRpcValue& value, const std::string& name);

/**
 * @brief Reads a node's private parameters through the parameter table (parameter_table.h): one description of each
 *        key, shared by every node that reads it, checked the same way everywhere.
 *
 * T is bool, int, double or std::string and must match the spec's type (a mismatch is a programming error,
 * std::logic_error). Bad values throw std::invalid_argument with the full parameter name; the nodes log it with
 * ROS_FATAL and stop.
 */
class ParamReader
{
public:
  /** @param[in] node one NodeFlag: the table rows of this node are its keys */
  ParamReader(const ros::NodeHandle& pnh, unsigned node);

  /** @brief A key with a default (absent = the default) or a required key (absent = error). */
  template <class T>
  T get(const std::string& key) const;
  /** @brief An optional key: nullopt when absent. */
  template <class T>
  std::optional<T> getOptional(const std::string& key) const;
  /** @brief value = the given value when the key is set (profile keys); @return whether it was set */
  template <class T>
  bool override(const std::string& key, T& value) const;

  /** @brief Warn (ROS_WARN, once per key) about keys under the node's namespace that it does not read, with the
   *         closest known key. @return how many */
  std::size_t warnUnknownKeys() const;

  /** @brief Full parameter name of key, e.g. /aucb_planner/planner. */
  std::string fullName(const std::string& key) const;

private:
  const ParamSpec& spec(const std::string& key, ParamType type) const;
  std::optional<ParamValue> given(const ParamSpec& spec) const;

  ros::NodeHandle pnh_;
  unsigned node_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_PARAM_READER_H
