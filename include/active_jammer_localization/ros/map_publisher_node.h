// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_PUBLISHER_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_PUBLISHER_NODE_H

#include <ros/ros.h>

#include <string>

#include "active_jammer_localization/ros/map_conversions.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief Thin ROS wrapper around world::WorldModel: loads a scenario once and publishes, latched,
 *        the obstacle grid on `map` (nav_msgs/OccupancyGrid) and the building model on `~buildings`
 *        (visualization_msgs/MarkerArray).
 *
 * Private parameters (config/map_publisher.yaml): `scenario` (required), `frame_id`, `obstacle_min_height`,
 * `octree_resolution`, `publish_buildings`, `marker_alpha`.
 */
class MapPublisherNode
{
public:
  /** @param[in] nh public handle (for `map`) @param[in] pnh private handle (parameters, `~buildings`) */
  MapPublisherNode(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read parameters, load the scenario, advertise and publish. @return false (logged) on any error */
  bool initialize();

  const world::WorldModel& world() const { return world_; }

private:
  /** @brief Fill the members from the private handle. @return false when a required key is missing */
  bool loadParams();

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Publisher map_pub_;
  ros::Publisher buildings_pub_;

  std::string scenario_;
  std::string frame_id_;
  bool publish_buildings_ = false;
  world::WorldParams world_params_;
  BuildingMarkerParams marker_params_;
  world::WorldModel world_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_PUBLISHER_NODE_H
