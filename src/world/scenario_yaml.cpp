// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/scenario_yaml.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace world
{
namespace fs = std::filesystem;

namespace
{
const char* const kFormat = "ajl-scenario/1";
}  // namespace

ScenarioYaml::ScenarioYaml(const std::string& dir_or_yaml)
{
  std::error_code ec;
  fs::path yaml_path(dir_or_yaml);
  if (fs::is_directory(yaml_path, ec))
    yaml_path /= "scenario.yaml";
  if (!fs::is_regular_file(yaml_path, ec))
    throw ScenarioError(yaml_path.string() + ": scenario file does not exist");
  file_ = fs::absolute(yaml_path, ec).lexically_normal().string();
  try
  {
    root_ = YAML::LoadFile(file_);
  }
  catch (const YAML::Exception& e)
  {
    throw ScenarioError(file_ + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root_.IsMap())  // an empty file has no mark: line 1
    throw ScenarioError(file_ + ":" + std::to_string(std::max(0, root_.Mark().line) + 1) +
                        ": expected a YAML mapping at the top level");
  const YAML::Node format = root_["format"];
  if (!format)
    throw ScenarioError(file_ + ": key 'format': missing (expected '" + kFormat + "')");
  if (readString(format, "format") != kFormat)
    fail(format, "format", "unsupported format '" + format.Scalar() + "' (expected '" + kFormat + "')");
}

std::string ScenarioYaml::directory() const
{
  return fs::path(file_).parent_path().string();
}

void ScenarioYaml::fail(const YAML::Node& node, const std::string& key, const std::string& what) const
{
  std::ostringstream os;
  os << file_;
  if (node.IsDefined() && node.Mark().line >= 0)  // yaml-cpp marks are 0-based
    os << ":" << node.Mark().line + 1;
  os << ": key '" << key << "': " << what;
  throw ScenarioError(os.str());
}

double ScenarioYaml::readDouble(const YAML::Node& node, const std::string& key) const
{
  if (!node.IsScalar())
    fail(node, key, "expected a number");
  double v = 0.0;
  const std::string text = node.Scalar();
  try
  {
    std::size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size())
      throw std::invalid_argument(text);
  }
  catch (const std::exception&)
  {
    fail(node, key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(v))
    fail(node, key, "must be finite, got '" + text + "'");
  return v;
}

std::string ScenarioYaml::readString(const YAML::Node& node, const std::string& key) const
{
  if (!node.IsScalar())
    fail(node, key, "expected a string");
  return node.Scalar();
}

std::vector<double> ScenarioYaml::readList(const YAML::Node& node, const std::string& key, std::size_t n) const
{
  if (!node.IsSequence() || node.size() != n)
    fail(node, key, "expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(readDouble(node[k], key + "[" + std::to_string(k) + "]"));
  return out;
}

std::string ScenarioYaml::resolvePath(const YAML::Node& node, const std::string& key) const
{
  const std::string rel = readString(node, key);
  if (rel.empty())
    fail(node, key, "empty path");
  fs::path p(rel);
  if (p.is_relative())
    p = fs::path(file_).parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    fail(node, key, "file '" + p.string() + "' does not exist");
  return p.string();
}

void ScenarioYaml::warnUnknown(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& known,
                               std::vector<std::string>& warnings) const
{
  for (const auto& kv : map)
  {
    const std::string key = kv.first.Scalar();
    if (known.count(key) == 0)
      warnings.push_back(file_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": unknown key '" + prefix + key +
                         "' ignored");
  }
}

}  // namespace world
}  // namespace active_jammer_localization
