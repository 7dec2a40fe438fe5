// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the rostests: polling with a wall-clock timeout and planar tf2 transforms.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>

#include <cmath>
#include <functional>
#include <string>

namespace ajl_ros_test
{
/** @brief Poll done() every 20 ms until it holds or timeout_s [s] of wall time passed. @return done() */
inline bool waitUntil(const std::function<bool()>& done, double timeout_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    if (done())
      return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

/** @brief map -> child at (x, y) [m] with heading yaw [rad], stamped now. */
inline geometry_msgs::TransformStamped planarTransform(const std::string& child, double x, double y, double yaw = 0.0)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "map";
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.rotation.z = std::sin(0.5 * yaw);
  t.transform.rotation.w = std::cos(0.5 * yaw);
  return t;
}

}  // namespace ajl_ros_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H
