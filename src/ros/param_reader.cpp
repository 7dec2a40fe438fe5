// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/param_reader.h"

#include <ros/console.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace active_jammer_localization
{
namespace
{
template <class T>
constexpr ParamType typeOf();
template <>
constexpr ParamType typeOf<bool>()
{
  return ParamType::kBool;
}
template <>
constexpr ParamType typeOf<int>()
{
  return ParamType::kInt;
}
template <>
constexpr ParamType typeOf<double>()
{
  return ParamType::kDouble;
}
template <>
constexpr ParamType typeOf<std::string>()
{
  return ParamType::kString;
}

std::string text(const XmlRpc::XmlRpcValue& v)
{
  std::ostringstream ss;
  ss << v;
  return v.getType() == XmlRpc::XmlRpcValue::TypeString ? "\"" + ss.str() + "\"" : ss.str();
}

bool isInfText(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s == "inf" || s == ".inf" || s == "+inf" || s == "+.inf" || s == "infinity";
}

[[noreturn]] void fail(const std::string& name, const ParamSpec& spec, const std::string& got)
{
  std::string want;
  switch (spec.type)
  {
    case ParamType::kBool:
      want = "true or false";
      break;
    case ParamType::kInt:
      want = "an integer";
      break;
    case ParamType::kDouble:
      want = spec.allow_inf ? "a number or .inf (YAML) / \"inf\"" : "a number";
      break;
    case ParamType::kString:
      want = spec.list ? "a list of names or a non-empty comma-separated string" : "a non-empty string";
      break;
  }
  const std::string range = spec.rangeText();
  throw std::invalid_argument(name + " must be " + want + (range.empty() ? "" : ", " + range) +
                              (spec.unit.empty() ? "" : " [" + spec.unit + "]") + "; got " + got);
}
}  // namespace

ParamValue convertParamValue(const ParamSpec& spec, const XmlRpc::XmlRpcValue& value, const std::string& name)
{
  using V = XmlRpc::XmlRpcValue;
  const V::Type t = value.getType();
  ParamValue out;
  switch (spec.type)
  {
    case ParamType::kBool:
      if (t != V::TypeBoolean)
        fail(name, spec, text(value));
      out = static_cast<bool>(V(value));
      return out;
    case ParamType::kInt:
      if (t != V::TypeInt)
        fail(name, spec, text(value));
      out = static_cast<int>(V(value));
      break;
    case ParamType::kDouble:
    {
      double d;
      if (t == V::TypeDouble)
        d = static_cast<double>(V(value));
      else if (t == V::TypeInt)
        d = static_cast<int>(V(value));
      else if (t == V::TypeString && isInfText(static_cast<std::string>(V(value))))
        d = std::numeric_limits<double>::infinity();
      else
        fail(name, spec, text(value));
      if (std::isnan(d) || (std::isinf(d) && !(spec.allow_inf && d > 0)))
        fail(name, spec, text(value));
      out = d;
      break;
    }
    case ParamType::kString:
      if (spec.list && t == V::TypeArray)
      {
        std::string joined;
        for (int i = 0; i < value.size(); ++i)
        {
          const V item = value[i];
          if (item.getType() != V::TypeString || static_cast<std::string>(V(item)).empty() ||
              static_cast<std::string>(V(item)).find(',') != std::string::npos)
            fail(name, spec, "a list with the element " + text(item) + " (names must be non-empty, without commas)");
          joined += (i ? "," : "") + static_cast<std::string>(V(item));
        }
        if (joined.empty())
          fail(name, spec, "an empty list (leave the key out for one robot)");
        out = joined;
        break;
      }
      if (t != V::TypeString || static_cast<std::string>(V(value)).empty())
        fail(name, spec, t == V::TypeString ? "an empty string (leave the key out for its default)" : text(value));
      out = static_cast<std::string>(V(value));
      break;
  }
  if (!spec.choices.empty())
  {
    const std::string s = spec.type == ParamType::kString ? std::get<std::string>(out) : formatParamValue(out);
    if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
      fail(name, spec, text(value));
    return out;
  }
  if (spec.type == ParamType::kInt || spec.type == ParamType::kDouble)
  {
    const double d = spec.type == ParamType::kInt ? std::get<int>(out) : std::get<double>(out);
    const bool low = spec.min_open ? !(d > spec.min) : d < spec.min;
    if (low || (d > spec.max && !std::isinf(d)))
      fail(name, spec, text(value));
  }
  return out;
}

ParamReader::ParamReader(const ros::NodeHandle& pnh, unsigned node) : pnh_(pnh), node_(node) {}

std::string ParamReader::fullName(const std::string& key) const
{
  return pnh_.resolveName(key);
}

const ParamSpec& ParamReader::spec(const std::string& key, ParamType type) const
{
  const ParamSpec* s = findParamSpec(key, node_);
  if (s == nullptr)
    throw std::logic_error(std::string(nodeName(node_)) + " reads ~" + key + ", which the parameter table lacks");
  if (s->type != type)
    throw std::logic_error(std::string(nodeName(node_)) + " reads ~" + key + " with another type than the table's");
  return *s;
}

std::optional<ParamValue> ParamReader::given(const ParamSpec& spec) const
{
  XmlRpc::XmlRpcValue v;
  if (!pnh_.getParam(spec.key, v))
    return std::nullopt;
  return convertParamValue(spec, v, fullName(spec.key));
}

template <class T>
T ParamReader::get(const std::string& key) const
{
  const ParamSpec& s = spec(key, typeOf<T>());
  if (const std::optional<ParamValue> v = given(s))
    return std::get<T>(*v);
  if (s.default_value)
    return std::get<T>(*s.default_value);
  if (s.required)
    throw std::invalid_argument(fullName(key) + " is required: " + s.doc);
  throw std::logic_error(fullName(key) + " has no default: read it with getOptional()");
}

template <class T>
std::optional<T> ParamReader::getOptional(const std::string& key) const
{
  const ParamSpec& s = spec(key, typeOf<T>());
  if (const std::optional<ParamValue> v = given(s))
    return std::get<T>(*v);
  if (s.default_value)
    return std::get<T>(*s.default_value);
  return std::nullopt;
}

template <class T>
bool ParamReader::override(const std::string& key, T& value) const
{
  const std::optional<ParamValue> v = given(spec(key, typeOf<T>()));
  if (v)
    value = std::get<T>(*v);
  return v.has_value();
}

std::size_t ParamReader::warnUnknownKeys() const
{
  std::vector<std::string> names;
  if (!pnh_.getParamNames(names))
    return 0;
  const auto unknown = unknownParamKeys(names, pnh_.getNamespace(), node_);
  for (const auto& u : unknown)
    ROS_WARN_STREAM(pnh_.getNamespace() << ": parameter ~" << u.first << " is not read by " << nodeName(node_)
                                        << " and is ignored"
                                        << (u.second.empty() ? std::string() : " (did you mean ~" + u.second + "?)"));
  return unknown.size();
}

template bool ParamReader::get<bool>(const std::string&) const;
template int ParamReader::get<int>(const std::string&) const;
template double ParamReader::get<double>(const std::string&) const;
template std::string ParamReader::get<std::string>(const std::string&) const;
template std::optional<bool> ParamReader::getOptional<bool>(const std::string&) const;
template std::optional<int> ParamReader::getOptional<int>(const std::string&) const;
template std::optional<double> ParamReader::getOptional<double>(const std::string&) const;
template std::optional<std::string> ParamReader::getOptional<std::string>(const std::string&) const;
template bool ParamReader::override<bool>(const std::string&, bool&) const;
template bool ParamReader::override<int>(const std::string&, int&) const;
template bool ParamReader::override<double>(const std::string&, double&) const;
template bool ParamReader::override<std::string>(const std::string&, std::string&) const;

}  // namespace active_jammer_localization
