// SPDX-License-Identifier: BSD-3-Clause
// rostest: field_simulator reads the pose from tf2 and publishes RssReading messages with the scenario's
// frame, the pose's position and noise around the true field value; inside a building it publishes nothing.
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "active_jammer_localization/RssReading.h"
#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace
{
std::mutex g_mutex;
std::vector<active_jammer_localization::RssReading> g_readings;

void onReading(const active_jammer_localization::RssReading::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(g_mutex);
  g_readings.push_back(*msg);
}

void broadcastPose(tf2_ros::StaticTransformBroadcaster& tf, double x, double y)
{
  tf.sendTransform(ajl_ros_test::planarTransform("base_link", x, y));
}

std::size_t count()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_readings.size();
}
}  // namespace

TEST(FieldSimulator, PublishesNoisyReadingsAtThePose)
{
  ros::NodeHandle nh, pnh("~");
  std::string scenario;
  double fx = 0, fy = 0, bx = 0, by = 0;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  ASSERT_TRUE(pnh.getParam("free_x", fx) && pnh.getParam("free_y", fy));
  ASSERT_TRUE(pnh.getParam("building_x", bx) && pnh.getParam("building_y", by));
  namespace world = active_jammer_localization::world;
  namespace field = active_jammer_localization::field;
  world::WorldParams wp;
  wp.build_octree = false;
  const world::WorldModel w = world::WorldModel::load(scenario, wp);
  const field::FieldMapConstPtr field_map = field::GroundTruth::load(w).field();  // a copy: the truth is a temporary
  const field::FieldMap& f = *field_map;
  const double truth = std::max(f.rssAt(fx, fy), *w.scenario().measurement.floor_dbm);
  ASSERT_THROW(f.rssAt(bx, by), std::invalid_argument);

  ros::Subscriber sub = nh.subscribe("rss", 100, onReading);
  tf2_ros::StaticTransformBroadcaster tf;
  broadcastPose(tf, fx, fy);
  const ros::Time deadline = ros::Time::now() + ros::Duration(30.0);
  while (ros::ok() && count() < 60 && ros::Time::now() < deadline)
  {
    ros::spinOnce();
    ros::Duration(0.02).sleep();
  }
  std::vector<active_jammer_localization::RssReading> got;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    got = g_readings;
  }
  ASSERT_GE(got.size(), 60u) << "too few readings on rss";
  double sum = 0.0;
  for (const auto& r : got)
  {
    EXPECT_EQ(r.header.frame_id, "map");
    EXPECT_NEAR(r.position.x, fx, 1e-9);
    EXPECT_NEAR(r.position.y, fy, 1e-9);
    EXPECT_NEAR(r.variance, 2.5, 1e-12);
    sum += r.rss_dbm;
  }
  // Mean within 5 standard errors of the true value; readings are noisy, not all equal.
  EXPECT_NEAR(sum / got.size(), truth, 5.0 * std::sqrt(2.5 / got.size()));
  EXPECT_NE(got.front().rss_dbm, got.back().rss_dbm);

  // Inside a building: no readings at all.
  broadcastPose(tf, bx, by);
  ros::Duration(0.5).sleep();  // let the new pose reach the node
  ros::spinOnce();
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_readings.clear();
  }
  const ros::Time until = ros::Time::now() + ros::Duration(1.0);
  while (ros::Time::now() < until)
  {
    ros::spinOnce();
    ros::Duration(0.02).sleep();
  }
  EXPECT_EQ(count(), 0u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_field_simulator");
  return RUN_ALL_TESTS();
}
