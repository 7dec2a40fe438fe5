// SPDX-License-Identifier: BSD-3-Clause
#include <ros/ros.h>

#include "active_jammer_localization/ros/field_simulator_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "field_simulator");
  active_jammer_localization::FieldSimulatorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::spin();
  return 0;
}
