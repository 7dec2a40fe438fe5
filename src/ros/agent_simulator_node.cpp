// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/agent_simulator_node.h"

#include <geometry_msgs/TransformStamped.h>

#include <cmath>

#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/ros/param_reader.h"

namespace active_jammer_localization
{
AgentSimulatorNode::AgentSimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh)
{
}

bool AgentSimulatorNode::initialize()
{
  const ParamReader r(pnh_, kAgentSimulator);
  try
  {
    frame_id_ = r.get<std::string>("frame_id");
    robot_frame_ = r.get<std::string>("robot_frame");
    speed_ = r.get<double>("speed");
    rate_ = r.get<double>("rate");
    dwell_s_ = r.get<double>("dwell");
    x_ = r.get<double>("start_x");
    y_ = r.get<double>("start_y");
    yaw_ = r.get<double>("start_yaw");
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  pose_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("pose", 1, true);
  plan_sub_ = nh_.subscribe("plan", 2, &AgentSimulatorNode::planCallback, this);
  waypoints_sub_ = nh_.subscribe("waypoints", 2, &AgentSimulatorNode::waypointsCallback, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate_), &AgentSimulatorNode::timerCallback, this);
  last_tick_ = ros::Time::now();
  broadcast(last_tick_);
  ROS_INFO_STREAM(pnh_.getNamespace() << ": robot " << robot_frame_ << " at (" << x_ << ", " << y_ << ") in "
                                      << frame_id_ << ", " << speed_ << " m/s");
  return true;
}

void AgentSimulatorNode::planCallback(const nav_msgs::PathConstPtr& msg)
{
  plan_ = msg;
  tryStart();
}

void AgentSimulatorNode::waypointsCallback(const nav_msgs::PathConstPtr& msg)
{
  waypoints_ = msg;
  tryStart();
}

void AgentSimulatorNode::tryStart()
{
  if (!plan_ || !waypoints_ || plan_->header.stamp != waypoints_->header.stamp ||
      plan_->header.stamp == started_stamp_)
    return;
  started_stamp_ = plan_->header.stamp;
  route_.clear();
  dwell_left_s_ = 0.0;
  auto isWaypoint = [&](double x, double y) {
    for (const auto& w : waypoints_->poses)
      if (std::hypot(w.pose.position.x - x, w.pose.position.y - y) < 1e-6)
        return true;
    return false;
  };
  if (plan_->poses.size() > 1)
    for (const auto& p : plan_->poses)
      route_.push_back(Goal{p.pose.position.x, p.pose.position.y, isWaypoint(p.pose.position.x, p.pose.position.y)});
  else
    for (const auto& w : waypoints_->poses)  // no path (ris): drive straight to each waypoint
      route_.push_back(Goal{w.pose.position.x, w.pose.position.y, true});
}

void AgentSimulatorNode::timerCallback(const ros::TimerEvent&)
{
  const ros::Time now = ros::Time::now();
  double dt = (now - last_tick_).toSec();
  last_tick_ = now;
  if (dt < 0.0 || dt > 1.0)
    dt = 1.0 / rate_;  // clock jumps (sim time, rosbag loops) must not teleport the robot
  while (dt > 0.0 && (!route_.empty() || dwell_left_s_ > 0.0))
  {
    if (dwell_left_s_ > 0.0)
    {
      const double used = std::min(dt, dwell_left_s_);
      dwell_left_s_ -= used;
      dt -= used;
      continue;
    }
    const Goal g = route_.front();
    const double dx = g.x - x_, dy = g.y - y_;
    const double d = std::hypot(dx, dy);
    const double step = speed_ * dt;
    if (d > 1e-9)
      yaw_ = std::atan2(dy, dx);
    if (step >= d)
    {
      x_ = g.x;
      y_ = g.y;
      dt -= d / speed_;
      route_.pop_front();
      if (g.waypoint)
        dwell_left_s_ = dwell_s_;
    }
    else
    {
      x_ += dx / d * step;
      y_ += dy / d * step;
      dt = 0.0;
    }
  }
  broadcast(now);
}

void AgentSimulatorNode::broadcast(const ros::Time& stamp)
{
  const geometry_msgs::TransformStamped t = toPlanarTransform(frame_id_, robot_frame_, x_, y_, yaw_, stamp);
  broadcaster_.sendTransform(t);
  geometry_msgs::PoseStamped p;
  p.header = t.header;
  p.pose.position.x = x_;
  p.pose.position.y = y_;
  p.pose.orientation = t.transform.rotation;
  pose_pub_.publish(p);
}

}  // namespace active_jammer_localization
