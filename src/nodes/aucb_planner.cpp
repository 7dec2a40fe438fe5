// SPDX-License-Identifier: BSD-3-Clause
#include <ros/ros.h>

#include "active_jammer_localization/ros/aucb_planner_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "aucb_planner");
  active_jammer_localization::AucbPlannerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::spin();
  return 0;
}
