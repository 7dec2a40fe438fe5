// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/map_publisher_node.h"

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include <exception>

namespace active_jammer_localization
{
MapPublisherNode::MapPublisherNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

bool MapPublisherNode::loadParams()
{
  if (!pnh_.getParam("scenario", scenario_) || scenario_.empty())
  {
    ROS_FATAL_STREAM("map_publisher: required parameter ~scenario (scenario directory or YAML) is not set");
    return false;
  }
  pnh_.param<std::string>("frame_id", frame_id_, "");
  pnh_.param("publish_buildings", publish_buildings_, true);
  pnh_.param("obstacle_min_height", world_params_.obstacle_min_height_m, 0.5);
  pnh_.param("octree_resolution", world_params_.octree_resolution_m, 0.0);
  double alpha = 0.9;
  pnh_.param("marker_alpha", alpha, alpha);
  marker_params_.alpha = static_cast<float>(alpha);
  world_params_.build_octree = publish_buildings_;
  if (world_params_.obstacle_min_height_m < 0.0 || world_params_.octree_resolution_m < 0.0 || alpha < 0.0 ||
      alpha > 1.0)
  {
    ROS_FATAL_STREAM("map_publisher: obstacle_min_height and octree_resolution must be >= 0, marker_alpha in [0,1]");
    return false;
  }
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
