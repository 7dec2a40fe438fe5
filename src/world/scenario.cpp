// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace active_jammer_localization
{
namespace world
{
namespace
{
namespace fs = std::filesystem;

const char* const kFormat = "ajl-scenario/1";

/** Builds "file:line: key 'k': what" messages; yaml-cpp marks are 0-based. */
class Context
{
public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& what) const
  {
    std::ostringstream os;
    os << file_;
    if (node.IsDefined() && node.Mark().line >= 0)
      os << ":" << node.Mark().line + 1;
    os << ": key '" << key << "': " << what;
    throw ScenarioError(os.str());
  }

  const std::string& file() const { return file_; }

private:
  std::string file_;
};

double readDouble(const Context& ctx, const YAML::Node& node, const std::string& key)
{
  if (!node.IsScalar())
    ctx.fail(node, key, "expected a number");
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
    ctx.fail(node, key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(v))
    ctx.fail(node, key, "must be finite, got '" + text + "'");
  return v;
}

std::string readString(const Context& ctx, const YAML::Node& node, const std::string& key)
{
  if (!node.IsScalar())
    ctx.fail(node, key, "expected a string");
  return node.Scalar();
}

std::vector<double> readList(const Context& ctx, const YAML::Node& node, const std::string& key, std::size_t n)
{
  if (!node.IsSequence() || node.size() != n)
    ctx.fail(node, key, "expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(readDouble(ctx, node[k], key + "[" + std::to_string(k) + "]"));
  return out;
}

/** Warn about keys of a map that are not in `known`. */
void warnUnknown(const Context& ctx, const YAML::Node& map, const std::string& prefix,
                 const std::set<std::string>& known, std::vector<std::string>& warnings)
{
  for (const auto& kv : map)
  {
    const std::string key = kv.first.Scalar();
    if (known.count(key) == 0)
      warnings.push_back(ctx.file() + ":" + std::to_string(kv.first.Mark().line + 1) + ": unknown key '" + prefix +
                         key + "' ignored");
  }
}

std::string resolvePath(const Context& ctx, const YAML::Node& node, const std::string& key, const fs::path& dir)
{
  const std::string rel = readString(ctx, node, key);
  if (rel.empty())
    ctx.fail(node, key, "empty path");
  fs::path p(rel);
  if (p.is_relative())
    p = dir / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    ctx.fail(node, key, "file '" + p.string() + "' does not exist");
  return p.string();
}
}  // namespace

Scenario loadScenario(const std::string& dir_or_yaml)
{
  std::error_code ec;
  fs::path yaml_path(dir_or_yaml);
  if (fs::is_directory(yaml_path, ec))
    yaml_path /= "scenario.yaml";
  if (!fs::is_regular_file(yaml_path, ec))
    throw ScenarioError(yaml_path.string() + ": scenario file does not exist");
  yaml_path = fs::absolute(yaml_path, ec).lexically_normal();
  const Context ctx(yaml_path.string());

  YAML::Node root;
  try
  {
    root = YAML::LoadFile(yaml_path.string());
  }
  catch (const YAML::Exception& e)
  {
    throw ScenarioError(ctx.file() + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw ScenarioError(ctx.file() + ": expected a YAML mapping at the top level");

  Scenario s;
  s.directory = yaml_path.parent_path().string();
  const fs::path dir = yaml_path.parent_path();

  const YAML::Node format = root["format"];
  if (!format)
    throw ScenarioError(ctx.file() + ": key 'format': missing (expected '" + kFormat + "')");
  if (readString(ctx, format, "format") != kFormat)
    ctx.fail(format, "format", "unsupported format '" + format.Scalar() + "' (expected '" + kFormat + "')");

  s.name = root["name"] ? readString(ctx, root["name"], "name") : dir.filename().string();
  if (root["frame_id"])
    s.frame_id = readString(ctx, root["frame_id"], "frame_id");
  if (root["source"])
    s.source = readString(ctx, root["source"], "source");

  const YAML::Node grid = root["grid"];
  if (!grid)
    throw ScenarioError(ctx.file() + ": key 'grid': missing");
  if (!grid.IsMap())
    ctx.fail(grid, "grid", "expected a mapping with resolution, origin, size");
  for (const char* k : {"resolution", "origin", "size"})
    if (!grid[k])
      ctx.fail(grid, std::string("grid.") + k, "missing");
  s.grid.resolution = readDouble(ctx, grid["resolution"], "grid.resolution");
  if (s.grid.resolution <= 0.0)
    ctx.fail(grid["resolution"], "grid.resolution", "must be positive");
  const std::vector<double> origin = readList(ctx, grid["origin"], "grid.origin", 2);
  s.grid.origin_x = origin[0];
  s.grid.origin_y = origin[1];
  const std::vector<double> size = readList(ctx, grid["size"], "grid.size", 2);
  for (int k = 0; k < 2; ++k)
    if (size[k] < 1.0 || size[k] != std::floor(size[k]) || size[k] > 1e5)
      ctx.fail(grid["size"], "grid.size", "expected two positive integers");
  s.grid.nx = static_cast<int>(size[0]);
  s.grid.ny = static_cast<int>(size[1]);
  if (s.grid.cellCount() > 100000000u)  // 10^8 cells: several GB of rasters, surely a typo
    ctx.fail(grid["size"], "grid.size", "grid of " + std::to_string(s.grid.cellCount()) + " cells is too large");
  warnUnknown(ctx, grid, "grid.", {"resolution", "origin", "size"}, s.warnings);

  if (root["buildings"])
    s.buildings_path = resolvePath(ctx, root["buildings"], "buildings", dir);
  if (root["heights"])
    s.heights_path = resolvePath(ctx, root["heights"], "heights", dir);
  if (root["field"])
    s.field_path = resolvePath(ctx, root["field"], "field", dir);
  if (s.buildings_path.empty() && s.heights_path.empty())
    throw ScenarioError(ctx.file() + ": key 'heights': missing (one of 'heights' or 'buildings' is required)");

  if (root["geo_origin"])
  {
    const std::vector<double> g = readList(ctx, root["geo_origin"], "geo_origin", 2);
    if (std::abs(g[0]) > 90.0 || std::abs(g[1]) > 180.0)
      ctx.fail(root["geo_origin"], "geo_origin", "expected [lat, lon] in degrees");
    s.geo_origin = std::array<double, 2>{{g[0], g[1]}};
  }

  if (const YAML::Node jam = root["jammer"])
  {
    if (!jam.IsMap())
      ctx.fail(jam, "jammer", "expected a mapping");
    JammerSpec j;
    if (!jam["position"])
      ctx.fail(jam, "jammer.position", "missing");
    const std::vector<double> p = readList(ctx, jam["position"], "jammer.position", 3);
    j.position = {{p[0], p[1], p[2]}};
    if (jam["tx_power_dbm"])
      j.tx_power_dbm = readDouble(ctx, jam["tx_power_dbm"], "jammer.tx_power_dbm");
    if (jam["frequency_hz"])
    {
      j.frequency_hz = readDouble(ctx, jam["frequency_hz"], "jammer.frequency_hz");
      if (j.frequency_hz <= 0.0)
        ctx.fail(jam["frequency_hz"], "jammer.frequency_hz", "must be positive");
    }
    warnUnknown(ctx, jam, "jammer.", {"position", "tx_power_dbm", "frequency_hz"}, s.warnings);
    s.jammer = j;
  }

  if (const YAML::Node m = root["measurement"])
  {
    if (!m.IsMap())
      ctx.fail(m, "measurement", "expected a mapping");
    if (m["receiver_height"])
      s.measurement.receiver_height = readDouble(ctx, m["receiver_height"], "measurement.receiver_height");
    if (m["noise_variance"])
    {
      s.measurement.noise_variance = readDouble(ctx, m["noise_variance"], "measurement.noise_variance");
      if (s.measurement.noise_variance < 0.0)
        ctx.fail(m["noise_variance"], "measurement.noise_variance", "must not be negative");
    }
    if (m["floor_dbm"] && !m["floor_dbm"].IsNull())
      s.measurement.floor_dbm = readDouble(ctx, m["floor_dbm"], "measurement.floor_dbm");
    warnUnknown(ctx, m, "measurement.", {"receiver_height", "noise_variance", "floor_dbm"}, s.warnings);
  }

  warnUnknown(ctx, root, "",
              {"format", "name", "frame_id", "grid", "buildings", "heights", "field", "geo_origin", "jammer",
               "measurement", "source"},
              s.warnings);
  return s;
}

}  // namespace world
}  // namespace active_jammer_localization
