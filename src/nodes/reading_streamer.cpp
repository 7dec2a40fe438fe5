// SPDX-License-Identifier: BSD-3-Clause
// The soak harness: streams readings into gp_mapper and compares what it sent with ~status (docs/ROS.md "Soak").
#include <ros/ros.h>

#include "active_jammer_localization/ros/reading_streamer_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "reading_streamer");
  active_jammer_localization::ReadingStreamerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.initialize())
    return 1;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = node.run();
  spinner.stop();
  return rc;
}
