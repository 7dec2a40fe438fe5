// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/scenario.h"

#include <cmath>
#include <filesystem>

#include "active_jammer_localization/world/scenario_yaml.h"

namespace active_jammer_localization
{
namespace world
{
Scenario loadScenario(const std::string& dir_or_yaml)
{
  const ScenarioYaml yaml(dir_or_yaml);
  const YAML::Node& root = yaml.root();

  Scenario s;
  s.file = yaml.file();
  s.directory = yaml.directory();

  s.name = root["name"] ? yaml.readString(root["name"], "name")
                        : std::filesystem::path(s.directory).filename().string();
  if (root["frame_id"])
    s.frame_id = yaml.readString(root["frame_id"], "frame_id");
  if (root["source"])
    s.source = yaml.readString(root["source"], "source");

  const YAML::Node grid = root["grid"];
  if (!grid)
    throw ScenarioError(yaml.file() + ": key 'grid': missing");
  if (!grid.IsMap())
    yaml.fail(grid, "grid", "expected a mapping with resolution, origin, size");
  for (const char* k : {"resolution", "origin", "size"})
    if (!grid[k])
      yaml.fail(grid, std::string("grid.") + k, "missing");
  s.grid.resolution = yaml.readDouble(grid["resolution"], "grid.resolution");
  // Bounds keep every derived coordinate finite in float (MRPT's grid) and every cell and voxel key inside int.
  if (s.grid.resolution < 1e-3 || s.grid.resolution > 1e5)
    yaml.fail(grid["resolution"], "grid.resolution", "must be between 0.001 and 100000 m");
  const std::vector<double> origin = yaml.readList(grid["origin"], "grid.origin", 2);
  if (std::abs(origin[0]) > 1e8 || std::abs(origin[1]) > 1e8)
    yaml.fail(grid["origin"], "grid.origin", "must lie within 1e8 m of the frame origin");
  s.grid.origin_x = origin[0];
  s.grid.origin_y = origin[1];
  const std::vector<double> size = yaml.readList(grid["size"], "grid.size", 2);
  for (int k = 0; k < 2; ++k)
    if (size[k] < 1.0 || size[k] != std::floor(size[k]) || size[k] > 1e5)
      yaml.fail(grid["size"], "grid.size", "expected two positive integers");
  s.grid.nx = static_cast<int>(size[0]);
  s.grid.ny = static_cast<int>(size[1]);
  if (s.grid.cellCount() > 100000000u)  // 10^8 cells: several GB of rasters, surely a typo
    yaml.fail(grid["size"], "grid.size", "grid of " + std::to_string(s.grid.cellCount()) + " cells is too large");
  if (s.grid.width() > 1e8 || s.grid.height() > 1e8)
    yaml.fail(grid["size"], "grid.size", "grid wider than 1e8 m");
  yaml.warnUnknown(grid, "grid.", {"resolution", "origin", "size"}, s.warnings);

  if (root["buildings"])
    s.buildings_path = yaml.resolvePath(root["buildings"], "buildings");
  if (root["heights"])
    s.heights_path = yaml.resolvePath(root["heights"], "heights");
  if (s.buildings_path.empty() && s.heights_path.empty())
    throw ScenarioError(yaml.file() + ": key 'heights': missing (one of 'heights' or 'buildings' is required)");

  if (root["geo_origin"])
  {
    const std::vector<double> g = yaml.readList(root["geo_origin"], "geo_origin", 2);
    if (std::abs(g[0]) > 90.0 || std::abs(g[1]) > 180.0)
      yaml.fail(root["geo_origin"], "geo_origin", "expected [lat, lon] in degrees");
    s.geo_origin = std::array<double, 2>{{g[0], g[1]}};
  }

  if (const YAML::Node m = root["measurement"])
  {
    if (!m.IsMap())
      yaml.fail(m, "measurement", "expected a mapping");
    if (m["receiver_height"])
      s.measurement.receiver_height = yaml.readDouble(m["receiver_height"], "measurement.receiver_height");
    if (m["noise_variance"])
    {
      s.measurement.noise_variance = yaml.readDouble(m["noise_variance"], "measurement.noise_variance");
      if (s.measurement.noise_variance < 0.0)
        yaml.fail(m["noise_variance"], "measurement.noise_variance", "must not be negative");
    }
    if (m["floor_dbm"] && !m["floor_dbm"].IsNull())
      s.measurement.floor_dbm = yaml.readDouble(m["floor_dbm"], "measurement.floor_dbm");
    yaml.warnUnknown(m, "measurement.", {"receiver_height", "noise_variance", "floor_dbm"}, s.warnings);
  }

  // jammer, jammers and field are the ground truth: known keys, read by field::GroundTruth, not by the map.
  yaml.warnUnknown(root, "",
                   {"format", "name", "frame_id", "grid", "buildings", "heights", "geo_origin", "measurement", "source",
                    "jammer", "jammers", "field"},
                   s.warnings);
  return s;
}

}  // namespace world
}  // namespace active_jammer_localization
