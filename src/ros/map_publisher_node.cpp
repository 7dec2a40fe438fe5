// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/map_publisher_node.h"

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include <exception>
#include <optional>

#include "active_jammer_localization/ros/param_reader.h"

namespace active_jammer_localization
{
MapPublisherNode::MapPublisherNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

bool MapPublisherNode::loadParams()
{
  const ParamReader r(pnh_, kMapPublisher);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    frame_id_ = r.getOptional<std::string>("frame_id").value_or("");
    publish_buildings_ = r.get<bool>("publish_buildings");
    world_params_.obstacle_min_height_m = r.get<double>("obstacle_min_height");
    if (const std::optional<double> v = r.getOptional<double>("octree_resolution"))
      world_params_.octree_resolution_m = *v;
    marker_params_.alpha = static_cast<float>(r.get<double>("marker_alpha"));
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  world_params_.build_octree = publish_buildings_;
  return true;
}

bool MapPublisherNode::initialize()
{
  if (!loadParams())
    return false;
  try
  {
    world_ = world::WorldModel::load(scenario_, world_params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("map_publisher: cannot load scenario: " << e.what());
    return false;
  }
  for (const auto& w : world_.warnings())
    ROS_WARN_STREAM("map_publisher: " << w);
  if (frame_id_.empty())
    frame_id_ = world_.scenario().frame_id;

  const ros::Time now = ros::Time::now();
  nav_msgs::OccupancyGrid grid;
  if (!toOccupancyGrid(world_, frame_id_, now, grid))
  {
    ROS_FATAL_STREAM("map_publisher: MRPT -> OccupancyGrid conversion failed");
    return false;
  }
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  map_pub_.publish(grid);
  if (publish_buildings_)
  {
    buildings_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("buildings", 1, true);
    buildings_pub_.publish(buildingMarkers(world_, frame_id_, now, marker_params_));
  }
  const world::GridGeometry& g = world_.geometry();
  ROS_INFO_STREAM("map_publisher: '" << world_.scenario().name << "' " << g.nx << " x " << g.ny << " cells at "
                                     << g.resolution << " m, " << 100.0 * world_.obstacleShare() << " % obstacles, |F| = "
                                     << world_.feasibleSet().size() << ", " << world_.buildingCount()
                                     << " buildings, frame '" << frame_id_ << "'");
  return true;
}

}  // namespace active_jammer_localization
