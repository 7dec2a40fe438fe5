// SPDX-License-Identifier: BSD-3-Clause
// Single-process localizer for slow robot computers: gp_mapper and aucb_planner in one executable, sharing one tf2
// buffer; the acquisition grid goes from the mapper to the planner as a pointer (no serialisation). Parameters live
// in ~gp_mapper/ and ~aucb_planner/, topics under ~gp_mapper/ and ~aucb_planner/ (see launch/jammer_localizer.launch).
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include <memory>

#include "active_jammer_localization/ros/aucb_planner_node.h"
#include "active_jammer_localization/ros/gp_mapper_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "jammer_localizer");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  auto tf = std::make_shared<tf2_ros::Buffer>();
  tf2_ros::TransformListener listener(*tf);

  active_jammer_localization::AucbPlannerNode planner(nh, ros::NodeHandle(pnh, "aucb_planner"), tf);
  if (!planner.initialize(false))
    return 1;
  active_jammer_localization::GpMapperNode mapper(nh, ros::NodeHandle(pnh, "gp_mapper"), tf);
  mapper.setAcquisitionCallback(
      [&planner](const active_jammer_localization::FloatGridConstPtr& grid) { planner.acquisitionCallback(grid); });
  if (!mapper.initialize())
    return 1;
  ros::spin();
  return 0;
}
