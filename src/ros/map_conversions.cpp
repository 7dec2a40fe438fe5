// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/map_conversions.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/ros1bridge/map.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace active_jammer_localization
{
namespace
{
/** Blue (low) -> cyan -> yellow -> red (high) ramp, t in [0,1]. */
std_msgs::ColorRGBA ramp(double t, float alpha)
{
  t = std::clamp(t, 0.0, 1.0);
  std_msgs::ColorRGBA c;
  c.a = alpha;
  c.r = static_cast<float>(std::clamp(2.0 * t - 0.5, 0.0, 1.0));
  c.g = static_cast<float>(t < 0.75 ? std::clamp(2.0 * t, 0.0, 1.0) : 4.0 * (1.0 - t));
  c.b = static_cast<float>(std::clamp(1.0 - 2.0 * t, 0.0, 1.0));
  return c;
}

float tallest(const world::WorldModel& w)
{
  float h = 0.0f;
  for (float v : w.heights())
    h = std::max(h, v);
  return h;
}
}  // namespace

bool toOccupancyGrid(const world::WorldModel& world, const std::string& frame_id, const ros::Time& stamp,
                     nav_msgs::OccupancyGrid& msg)
{
  std_msgs::Header header;
  header.frame_id = frame_id;
  header.stamp = stamp;
  if (!mrpt::ros1bridge::toROS(world.occupancyGrid(), msg, header))
    return false;
  const world::GridGeometry& g = world.geometry();
  if (static_cast<int>(msg.info.width) != g.nx || static_cast<int>(msg.info.height) != g.ny ||
      msg.data.size() != g.cellCount())
    return false;
  msg.info.map_load_time = stamp;
  msg.info.origin.position.x = g.origin_x;
  msg.info.origin.position.y = g.origin_y;
  msg.info.origin.position.z = 0.0;
  msg.info.origin.orientation.x = msg.info.origin.orientation.y = msg.info.origin.orientation.z = 0.0;
  msg.info.origin.orientation.w = 1.0;
  return true;
}

visualization_msgs::MarkerArray buildingMarkers(const world::WorldModel& world, const std::string& frame_id,
                                                const ros::Time& stamp, const BuildingMarkerParams& params)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.header.stamp = stamp;
  clear.ns = params.ns;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  const double top = params.max_color_height > 0.0f ? params.max_color_height : std::max(1.0f, tallest(world));
  const double ground = world.groundZ();
  auto newList = [&](int id, double size, double size_z) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = stamp;
    m.ns = params.ns;
    m.id = id;
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = size;
    m.scale.z = size_z;
    m.color = ramp(1.0, params.alpha);
    return m;
  };

  if (const auto tree = world.octree())
  {
    // Leaves of one depth share a size: one CUBE_LIST each, as octomap_server's occupied_cells_vis_array.
    std::map<unsigned, visualization_msgs::Marker> by_depth;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    {
      if (!tree->isNodeOccupied(*it))
        continue;
      auto found = by_depth.find(it.getDepth());
      if (found == by_depth.end())
        found = by_depth.emplace(it.getDepth(), newList(static_cast<int>(it.getDepth()), it.getSize(), it.getSize())).first;
      geometry_msgs::Point p;
      p.x = it.getX();
      p.y = it.getY();
      p.z = it.getZ();
      found->second.points.push_back(p);
      found->second.colors.push_back(ramp((p.z - ground) / top, params.alpha));
    }
    for (auto& kv : by_depth)
      out.markers.push_back(std::move(kv.second));
    return out;
  }

  // No octree: one box per obstacle cell, height from the raster (heights differ, so one CUBE marker each
  // would be heavy; a CUBE_LIST of unit-height cubes stacked per metre keeps one marker).
  const world::GridGeometry& g = world.geometry();
  visualization_msgs::Marker m = newList(0, g.resolution, 1.0);
  for (std::size_t k = 0; k < g.cellCount(); ++k)
  {
    if (world.obstacleMask()[k] == 0)
      continue;
    const world::Cell c = g.cellOfLinear(k);
    const int levels = std::max(1, static_cast<int>(std::ceil(world.heights()[k])));
    for (int l = 0; l < levels; ++l)
    {
      geometry_msgs::Point p;
      p.x = g.centerX(c.i);
      p.y = g.centerY(c.j);
      p.z = ground + l + 0.5;
      m.points.push_back(p);
      m.colors.push_back(ramp((l + 1.0) / top, params.alpha));
    }
  }
  out.markers.push_back(std::move(m));
  return out;
}

}  // namespace active_jammer_localization
