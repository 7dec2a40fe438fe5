// SPDX-License-Identifier: BSD-3-Clause
#include <ros/ros.h>

#include "active_jammer_localization/ros/gp_mapper_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "gp_mapper");
  active_jammer_localization::GpMapperNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::spin();
  return 0;
}
