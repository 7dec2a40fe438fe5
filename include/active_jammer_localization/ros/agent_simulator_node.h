// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_AGENT_SIMULATOR_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_AGENT_SIMULATOR_NODE_H

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <deque>
#include <string>

namespace active_jammer_localization
{
/**
 * @brief A point robot for closed-loop simulation: follows the planner's path at a constant speed and broadcasts
 *        `frame_id` -> `robot_frame` with tf2.
 *
 * Subscribes `plan` and `waypoints` (nav_msgs/Path, published by aucb_planner with the same stamp). When both of
 * one plan are in, it drives along the plan's poses (or, for a plan without motion such as RIS, straight to each
 * waypoint in turn), pausing `dwell` seconds at every waypoint. Publishes `~pose` (PoseStamped) for rviz.
 * Parameters: config/agent_simulator.yaml (`start_x`, `start_y`, `speed`, `rate`, `dwell`, frames).
 */
class AgentSimulatorNode
{
public:
  AgentSimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /** @return false (logged) on invalid parameters */
  bool initialize();

private:
  struct Goal
  {
    double x, y;
    bool waypoint;
  };
  void planCallback(const nav_msgs::PathConstPtr& msg);
  void waypointsCallback(const nav_msgs::PathConstPtr& msg);
  /** @brief Build the route once plan and waypoints of the same stamp are in. */
  void tryStart();
  void timerCallback(const ros::TimerEvent& e);
  void broadcast(const ros::Time& stamp);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  tf2_ros::TransformBroadcaster broadcaster_;
  std::string frame_id_;
  std::string robot_frame_;
  double speed_ = 0.0;
  double rate_ = 0.0;
  double dwell_s_ = 0.0;
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0;
  std::deque<Goal> route_;
  double dwell_left_s_ = 0.0;
  nav_msgs::PathConstPtr plan_, waypoints_;
  ros::Time started_stamp_;
  ros::Time last_tick_;
  ros::Subscriber plan_sub_, waypoints_sub_;
  ros::Publisher pose_pub_;
  ros::Timer timer_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_AGENT_SIMULATOR_NODE_H
