// SPDX-License-Identifier: BSD-3-Clause
#include <ros/ros.h>

#include "active_jammer_localization/ros/agent_simulator_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "agent_simulator");
  active_jammer_localization::AgentSimulatorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::spin();
  return 0;
}
