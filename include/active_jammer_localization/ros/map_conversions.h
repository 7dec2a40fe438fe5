// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_CONVERSIONS_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_CONVERSIONS_H

#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief The world's obstacle grid as nav_msgs/OccupancyGrid (100 = obstacle, 0 = free), converted from its MRPT
 *        grid by mrpt::ros1bridge::toROS. info.origin is set to the exact scenario origin (MRPT snaps it).
 * @return false when the MRPT conversion fails or the sizes do not match the world's geometry
 */
bool toOccupancyGrid(const world::WorldModel& world, const std::string& frame_id, const ros::Time& stamp,
                     nav_msgs::OccupancyGrid& msg);

/** @brief How buildingMarkers() draws the building model. */
struct BuildingMarkerParams
{
  float alpha = 0.9f;          //!< marker opacity [0,1]
  float max_color_height = 0;  //!< height of the last colour of the ramp [m]; 0 = tallest building
  std::string ns = "buildings";
};

/**
 * @brief The building model as a MarkerArray: one CUBE_LIST per OctoMap leaf size (octomap_server style), cubes
 *        coloured by height above ground. Without an octree, one box per obstacle cell from the height raster.
 *        The first marker is a DELETEALL so that a re-publication replaces older markers.
 */
visualization_msgs::MarkerArray buildingMarkers(const world::WorldModel& world, const std::string& frame_id,
                                                const ros::Time& stamp,
                                                const BuildingMarkerParams& params = BuildingMarkerParams());

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_MAP_CONVERSIONS_H
