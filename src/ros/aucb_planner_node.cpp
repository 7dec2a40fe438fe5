// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/aucb_planner_node.h"

#include <geometry_msgs/PointStamped.h>
#include <tf2/exceptions.h>

#include <ompl/util/Console.h>

#include <cmath>
#include <limits>

#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/ros/param_reader.h"

namespace active_jammer_localization
{
namespace
{
/** OMPL's messages into rosconsole (logger ros.active_jammer_localization.ompl): its per-plan notes as debug. */
class RosconsoleOmplOutput : public ompl::msg::OutputHandler
{
public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override
  {
    if (level >= ompl::msg::LOG_ERROR)
      ROS_ERROR_STREAM_NAMED("ompl", "OMPL: " << text);
    else if (level == ompl::msg::LOG_WARN)
      ROS_WARN_STREAM_NAMED("ompl", "OMPL: " << text);
    else
      ROS_DEBUG_STREAM_NAMED("ompl", "OMPL: " << text);
  }
};

void routeOmplToRosconsole()
{
  static RosconsoleOmplOutput handler;
  ompl::msg::useOutputHandler(&handler);
  ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);  // rosconsole's level decides what is shown
}
}  // namespace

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
  const ParamReader r(pnh_, kAucbPlanner);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    frame_id_ = r.getOptional<std::string>("frame_id").value_or("");
    robot_frame_ = r.get<std::string>("robot_frame");
    strategy_name_ = r.get<std::string>("strategy");
    replan_ = r.get<std::string>("replan");
    strategy_params_.planner = r.get<std::string>("planner");
    strategy_params_.planner_time_limit_s = r.get<double>("planner_time_limit");
    strategy_params_.measurements = r.get<int>("readings_per_iteration");
    strategy_params_.budget_steps = r.get<double>("budget_steps");
    strategy_params_.lambda_len = r.get<double>("lambda_len");
    strategy_params_.lambda_info = r.get<double>("lambda_info");
    strategy_params_.connectivity = r.get<int>("connectivity");
    seed_ = r.get<int>("seed");
    goal_tolerance_m_ = r.getOptional<double>("goal_tolerance");
    replan_timeout_s_ = r.get<double>("replan_timeout");
    check_rate_hz_ = r.get<double>("check_rate");
    tf_timeout_s_ = r.get<double>("tf_timeout");
    world_params_.obstacle_min_height_m = r.get<double>("obstacle_min_height");
    strategy_ = planning::makeSamplingStrategy(strategy_name_, strategy_params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  rng_.seed(static_cast<std::mt19937::result_type>(seed_));
  return true;
}

bool AucbPlannerNode::initialize(bool subscribe)
{
  routeOmplToRosconsole();
  if (!loadParams())
    return false;
  try
  {
    world_params_.build_octree = false;
    world_ = world::WorldModel::load(scenario_, world_params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": cannot load scenario " << scenario_ << ": " << e.what());
    return false;
  }
  if (frame_id_.empty())
    frame_id_ = world_.scenario().frame_id.empty() ? "map" : world_.scenario().frame_id;
  if (!goal_tolerance_m_)
    goal_tolerance_m_ = 0.75 * world_.geometry().resolution;

  plan_pub_ = pnh_.advertise<nav_msgs::Path>("plan", 1, true);
  waypoints_pub_ = pnh_.advertise<nav_msgs::Path>("waypoints", 1, true);
  target_pub_ = pnh_.advertise<geometry_msgs::PointStamped>("target", 1, true);
  if (subscribe)
    acquisition_sub_ = nh_.subscribe("acquisition", 2, &AucbPlannerNode::acquisitionCallback, this);
  next_srv_ = pnh_.advertiseService("next_waypoints", &AucbPlannerNode::nextWaypointsService, this);
  reset_srv_ = pnh_.advertiseService("reset", &AucbPlannerNode::resetService, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / check_rate_hz_), &AucbPlannerNode::timerCallback, this);
  ROS_INFO_STREAM(pnh_.getNamespace() << ": strategy " << strategy_->name() << " (planner "
                                      << strategy_params_.planner << "), b_n "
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
      go = std::hypot(x - goal_x_, y - goal_y_) <= *goal_tolerance_m_;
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
