// SPDX-License-Identifier: BSD-3-Clause
#include <ros/ros.h>

#include "active_jammer_localization/ros/map_publisher_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "map_publisher");
  active_jammer_localization::MapPublisherNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::spin();
  return 0;
}
