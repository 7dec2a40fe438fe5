// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the rostests: polling with a wall-clock timeout, planar tf2 transforms, the latest message of a
// topic, service calls and the planner's next waypoints.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H

#include <active_jammer_localization/NextWaypoints.h>
#include <active_jammer_localization/RssReading.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <random>
#include <string>

#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/world/world_model.h"

namespace ajl_ros_test
{
/** @brief The closed loops' D0: `count` simulated readings (map frame) at F cells drawn with `seed`, once `pub` has a
 *         subscriber (at most 30 s). @return false when nobody subscribed */
inline bool publishD0(ros::Publisher& pub, const active_jammer_localization::world::WorldModel& world,
                      active_jammer_localization::field::MeasurementSimulator& sim, int count = 35, unsigned seed = 5)
{
  const ros::WallTime t0 = ros::WallTime::now();
  while (ros::ok() && pub.getNumSubscribers() == 0 && (ros::WallTime::now() - t0).toSec() < 30.0)
    ros::WallDuration(0.05).sleep();
  if (pub.getNumSubscribers() == 0)
    return false;
  std::mt19937 rng(seed);
  const auto& F = world.feasibleSet();
  std::uniform_int_distribution<int> pick(0, static_cast<int>(F.size()) - 1);
  for (int k = 0; k < count; ++k)
  {
    const auto r = sim.readCell(F.cell(static_cast<std::size_t>(pick(rng))));
    active_jammer_localization::RssReading m;
    m.header.frame_id = "map";
    m.header.stamp = ros::Time::now();
    m.position.x = r.x;
    m.position.y = r.y;
    m.rss_dbm = r.rss_dbm;
    m.variance = r.variance;
    pub.publish(m);
  }
  return true;
}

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
  return active_jammer_localization::toPlanarTransform("map", child, x, y, yaw, ros::Time::now());
}

/** @brief Keeps the latest message of a topic (the test spins asynchronously). */
template <typename Msg>
class Latest
{
public:
  explicit Latest(const std::string& topic)
  {
    ros::NodeHandle nh;
    sub_ = nh.subscribe<Msg>(topic, 10, [this](const typename Msg::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      msg_ = m;
      ++count_;
    });
  }
  typename Msg::ConstPtr get() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return msg_;
  }
  long count() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

private:
  mutable std::mutex mutex_;
  typename Msg::ConstPtr msg_;
  long count_ = 0;
  ros::Subscriber sub_;
};

/** @brief Call a service once it is advertised (waits at most 30 s). */
template <typename Srv>
bool call(const std::string& name, Srv& srv)
{
  if (!ros::service::waitForService(name, ros::Duration(30.0)))
    return false;
  return ros::service::call(name, srv);
}

/** @brief Next waypoints of a planner (service <planner>/next_waypoints) once it planned from gp_mapper update
 *         `update` (waits at most 40 s). */
inline bool waypointsOfUpdate(const std::string& planner, std::uint32_t update,
                              active_jammer_localization::NextWaypoints::Response& out)
{
  return waitUntil(
      [&] {
        active_jammer_localization::NextWaypoints srv;
        srv.request.replan = false;
        if (!call(planner + "/next_waypoints", srv) || !srv.response.success)
          return false;
        out = srv.response;
        return srv.response.update == update && !srv.response.waypoints.poses.empty();
      },
      40.0);
}

/** @brief The same positions, pose by pose (`what` names the comparison in failures). */
inline void expectSamePoses(const nav_msgs::Path& a, const nav_msgs::Path& b, const char* what)
{
  ASSERT_EQ(a.poses.size(), b.poses.size()) << what;
  for (std::size_t k = 0; k < a.poses.size(); ++k)
  {
    EXPECT_DOUBLE_EQ(a.poses[k].pose.position.x, b.poses[k].pose.position.x) << what << " pose " << k;
    EXPECT_DOUBLE_EQ(a.poses[k].pose.position.y, b.poses[k].pose.position.y) << what << " pose " << k;
  }
}
}  // namespace ajl_ros_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_ROS_ROS_TEST_SUPPORT_H
