// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_AUCB_PLANNER_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_AUCB_PLANNER_NODE_H

#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/NextWaypoints.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "active_jammer_localization/planning/sampling_strategy.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief The planner node: a thin ROS wrapper around a planning::SamplingStrategy (A-UCB* "aucb", "aucb_inf", or the
 *        baselines "rm", "ris"); A-UCB* plans through ompl::base::Planner::solve() with the `~planner` (AUCBStar, or
 *        an OMPL sampling planner on the same objective for comparison).
 *
 * Subscribes `acquisition` (FloatGrid from gp_mapper's `~acquisition_raw`, full precision) and reads the robot pose
 * with tf2 (`frame_id` -> `robot_frame`). With `replan: arrival` (default) it plans from the robot's cell when a map
 * newer than the last plan is there and the robot reached the end of the last plan (or `replan_timeout` passed);
 * with `replan: every_map` on every new map. Publishes `~plan` and `~waypoints` (nav_msgs/Path, latched, same
 * stamp) and `~target` (PointStamped). Services `~next_waypoints` (NextWaypoints) and `~reset` (Trigger).
 * Parameters: the parameter table (parameter_table.h), listed in config/aucb_planner.yaml; OMPL's messages go to
 * rosconsole.
 */
class AucbPlannerNode
{
public:
  /**
   * @param[in] nh public handle (topic `acquisition`)
   * @param[in] pnh private handle (parameters, outputs, services)
   * @param[in] tf shared tf2 buffer (single-process executable); null = own buffer and listener
   */
  AucbPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf = nullptr);

  /**
   * @brief Read parameters, load the scenario's feasible set, advertise.
   * @param[in] subscribe false in the single-process executable, which calls acquisitionCallback() directly
   * @return false (logged) on any error
   */
  bool initialize(bool subscribe = true);

  /** @brief Store a new acquisition map and plan when the replan policy says so. */
  void acquisitionCallback(const FloatGridConstPtr& msg);

  /** @brief Plans made so far. */
  long plans() const { return plans_; }

private:
  bool loadParams();
  /** @brief Robot cell from tf2. @return false (why set) without a transform */
  bool robotPosition(double& x, double& y, std::string& why) const;
  /** @brief Plan from the robot's cell with the latest map and publish. @return false (why set) on failure */
  bool planNow(std::string& why);
  /** @brief Apply the replan policy. */
  void maybePlan();
  void timerCallback(const ros::TimerEvent&);
  bool nextWaypointsService(NextWaypoints::Request& req, NextWaypoints::Response& res);
  bool resetService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::shared_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  // Parameters (parameter_table.cpp; config/aucb_planner.yaml).
  std::string scenario_;
  std::string frame_id_;
  std::string robot_frame_;
  std::string strategy_name_;
  std::string replan_;
  planning::StrategyParams strategy_params_;
  int seed_ = 0;
  std::optional<double> goal_tolerance_m_;  // absent: 0.75 grid cells
  double replan_timeout_s_ = 0.0;
  double check_rate_hz_ = 0.0;
  double tf_timeout_s_ = 0.0;
  world::WorldParams world_params_;

  world::WorldModel world_;
  planning::SamplingStrategyPtr strategy_;
  std::mt19937 rng_;

  FloatGridConstPtr map_;
  Eigen::VectorXd acquisition_;
  bool fresh_map_ = false;
  bool have_plan_ = false;
  double goal_x_ = 0.0, goal_y_ = 0.0;
  ros::Time plan_time_;
  long plans_ = 0;
  nav_msgs::Path plan_msg_, waypoints_msg_;
  std::uint32_t plan_update_ = 0;

  ros::Subscriber acquisition_sub_;
  ros::Publisher plan_pub_, waypoints_pub_, target_pub_;
  ros::ServiceServer next_srv_, reset_srv_;
  ros::Timer timer_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_AUCB_PLANNER_NODE_H
