// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/aucb_planner_node.h"

#include <geometry_msgs/PointStamped.h>
#include <tf2/exceptions.h>

#include <cmath>
#include <limits>

#include "active_jammer_localization/ros/localizer_conversions.h"

namespace active_jammer_localization
{
AucbPlannerNode::AucbPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf)
  : nh_(nh), pnh_(pnh), tf_(std::move(tf))
{
  if (!tf_)
  {
    tf_ = std::make_shared<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_);
  }
}

bool AucbPlannerNode::loadParams()
{
  if (!pnh_.getParam("scenario", scenario_))
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": parameter ~scenario (scenario directory or scenario.yaml) is required");
    return false;
  }
  pnh_.param<std::string>("frame_id", frame_id_, "");
  pnh_.param<std::string>("robot_frame", robot_frame_, "base_link");
  pnh_.param<std::string>("strategy", strategy_name_, "aucb");
  pnh_.param<std::string>("replan", replan_, "arrival");
  pnh_.param("readings_per_iteration", strategy_params_.measurements, 2);
  pnh_.param("budget_steps", strategy_params_.budget_steps, 50.0);
  pnh_.param("lambda_len", strategy_params_.lambda_len, 1.0);
  pnh_.param("lambda_info", strategy_params_.lambda_info, 0.5);
  pnh_.param("connectivity", strategy_params_.connectivity, 8);
  pnh_.param("seed", seed_, 1);
  pnh_.param("goal_tolerance", goal_tolerance_m_, 0.0);
  pnh_.param("replan_timeout", replan_timeout_s_, 60.0);
  pnh_.param("check_rate", check_rate_hz_, 10.0);
  pnh_.param("tf_timeout", tf_timeout_s_, 0.1);
  if (strategy_params_.budget_steps < 0.0)
    strategy_params_.budget_steps = planning::kInfiniteBudget;
  if (replan_ != "arrival" && replan_ != "every_map")
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": ~replan must be 'arrival' or 'every_map', got '" << replan_ << "'");
    return false;
  }
  if (!(check_rate_hz_ > 0.0) || !(replan_timeout_s_ > 0.0) || seed_ < 0 || !(tf_timeout_s_ >= 0.0))
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": check_rate and replan_timeout must be > 0, seed and tf_timeout >= 0");
    return false;
  }
  try
  {
    strategy_ = planning::makeSamplingStrategy(strategy_name_, strategy_params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  rng_.seed(static_cast<std::mt19937::result_type>(seed_));
  return true;
}

bool AucbPlannerNode::initialize(bool subscribe)
{
  if (!loadParams())
    return false;
  try
  {
    world::WorldParams wp;
    wp.build_octree = false;
    pnh_.param("obstacle_min_height", wp.obstacle_min_height_m, 0.5);
    world_ = world::WorldModel::load(scenario_, wp);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": cannot load scenario " << scenario_ << ": " << e.what());
    return false;
  }
  if (frame_id_.empty())
    frame_id_ = world_.scenario().frame_id.empty() ? "map" : world_.scenario().frame_id;
  if (goal_tolerance_m_ <= 0.0)
    goal_tolerance_m_ = 0.75 * world_.geometry().resolution;

  plan_pub_ = pnh_.advertise<nav_msgs::Path>("plan", 1, true);
  waypoints_pub_ = pnh_.advertise<nav_msgs::Path>("waypoints", 1, true);
  target_pub_ = pnh_.advertise<geometry_msgs::PointStamped>("target", 1, true);
  if (subscribe)
    acquisition_sub_ = nh_.subscribe("acquisition", 2, &AucbPlannerNode::acquisitionCallback, this);
  next_srv_ = pnh_.advertiseService("next_waypoints", &AucbPlannerNode::nextWaypointsService, this);
  reset_srv_ = pnh_.advertiseService("reset", &AucbPlannerNode::resetService, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / check_rate_hz_), &AucbPlannerNode::timerCallback, this);
  ROS_INFO_STREAM(pnh_.getNamespace() << ": strategy " << strategy_->name() << ", b_n "
                                      << strategy_params_.measurements << ", delta " << strategy_params_.budget_steps
                                      << " steps, lambda_len " << strategy_params_.lambda_len << ", lambda_info "
                                      << strategy_params_.lambda_info << ", replan " << replan_ << ", frames "
                                      << frame_id_ << " -> " << robot_frame_);
  return true;
}

void AucbPlannerNode::acquisitionCallback(const FloatGridConstPtr& msg)
{
  Eigen::VectorXd values;
  if (strategy_->needsAcquisition())
  {
    std::string error;
    if (!fromFloatGrid(world_, *msg, values, error))
    {
      ROS_ERROR_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": acquisition map ignored: " << error);
      return;
    }
  }
  map_ = msg;
  acquisition_ = std::move(values);
  fresh_map_ = true;
  maybePlan();
}

bool AucbPlannerNode::robotPosition(double& x, double& y, std::string& why) const
{
  try
  {
    const geometry_msgs::TransformStamped t =
        tf_->lookupTransform(frame_id_, robot_frame_, ros::Time(0), ros::Duration(tf_timeout_s_));
    x = t.transform.translation.x;
    y = t.transform.translation.y;
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    why = e.what();
    return false;
  }
}

void AucbPlannerNode::maybePlan()
{
  if (!map_ || !fresh_map_)
    return;
  bool go = replan_ == "every_map" || !have_plan_;
  if (!go)
  {
    double x = 0.0, y = 0.0;
    std::string why;
    if (robotPosition(x, y, why))
      go = std::hypot(x - goal_x_, y - goal_y_) <= goal_tolerance_m_;
    go = go || (ros::Time::now() - plan_time_).toSec() > replan_timeout_s_;
  }
  std::string why;
  if (go && !planNow(why))
    ROS_WARN_STREAM_THROTTLE(2.0, pnh_.getNamespace() << ": cannot plan yet: " << why);
}

bool AucbPlannerNode::planNow(std::string& why)
{
  if (!map_)
  {
    why = "no acquisition map received yet";
    return false;
  }
  double x = 0.0, y = 0.0;
  if (!robotPosition(x, y, why))
  {
    why = "no robot pose (" + frame_id_ + " -> " + robot_frame_ + "): " + why;
    return false;
  }
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  const world::Cell cell = g.cellAt(x, y);
  int agent = F.indexOf(cell);
  if (agent < 0)
  {
    agent = F.nearestIndex(cell);
    ROS_WARN_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": robot at (" << x << ", " << y
                                                      << ") is not on a feasible cell; planning from the nearest one");
  }
  planning::StrategyRequest request;
  if (map_->has_target)
    request.target = g.cellAt(map_->target.x, map_->target.y);
  planning::StrategyResult r;
  try
  {
    r = strategy_->next(F, agent, acquisition_, rng_, request);
  }
  catch (const std::exception& e)
  {
    why = e.what();
    fresh_map_ = false;  // this map cannot be planned on; wait for the next one
    return false;
  }
  if (!r.message.empty())
    ROS_INFO_STREAM_THROTTLE(10.0, pnh_.getNamespace() << ": " << planning::statusName(r.status) << ": " << r.message);

  const ros::Time stamp = ros::Time::now();
  plan_msg_ = toPath(g, r.path_cells, frame_id_, stamp);
  waypoints_msg_ = toPath(g, r.waypoint_cells, frame_id_, stamp);
  plan_pub_.publish(plan_msg_);
  waypoints_pub_.publish(waypoints_msg_);
  geometry_msgs::PointStamped target;
  target.header = plan_msg_.header;
  target.point = cellCenter(g, r.target >= 0 ? F.cell(static_cast<std::size_t>(r.target)) : r.agent_cell);
  target_pub_.publish(target);

  // The robot has arrived when it reaches the end of the path (rm/aucb), or the last waypoint (ris: no path).
  const world::Cell goal = r.path_cells.size() > 1 || r.waypoint_cells.empty() ? r.agent_cell : r.waypoint_cells.back();
  goal_x_ = g.centerX(goal.i);
  goal_y_ = g.centerY(goal.j);
  have_plan_ = true;
  fresh_map_ = false;
  plan_time_ = stamp;
  plan_update_ = map_->update;
  ++plans_;
  ROS_DEBUG_STREAM(pnh_.getNamespace() << ": plan " << plans_ << " from update " << map_->update << ": "
                                       << r.path_cells.size() << " cells, " << r.waypoint_cells.size()
                                       << " waypoints, " << r.length_m << " m");
  return true;
}

void AucbPlannerNode::timerCallback(const ros::TimerEvent&)
{
  maybePlan();
}

bool AucbPlannerNode::nextWaypointsService(NextWaypoints::Request& req, NextWaypoints::Response& res)
{
  std::string why;
  if (req.replan || !have_plan_)
  {
    if (!planNow(why))
    {
      res.success = false;
      res.message = why;
      return true;
    }
  }
  res.success = true;
  res.message = "plan " + std::to_string(plans_) + " (" + strategy_->name() + ")";
  res.waypoints = waypoints_msg_;
  res.plan = plan_msg_;
  res.update = plan_update_;
  return true;
}

bool AucbPlannerNode::resetService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  rng_.seed(static_cast<std::mt19937::result_type>(seed_));
  map_.reset();
  acquisition_.resize(0);
  fresh_map_ = have_plan_ = false;
  plan_msg_ = nav_msgs::Path();
  waypoints_msg_ = nav_msgs::Path();
  res.success = true;
  res.message = "planner reset (no map, no plan, generator reseeded)";
  return true;
}

}  // namespace active_jammer_localization
