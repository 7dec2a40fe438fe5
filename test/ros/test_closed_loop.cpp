// SPDX-License-Identifier: BSD-3-Clause
// rostest: the closed-loop simulation on maps/tiny_canyon localises the jammer (test_closed_loop.test: two nodes;
// test_jammer_localizer.test: the single-process executable, same test with ~prefix).
#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/JammerEstimate.h>
#include <active_jammer_localization/RssReading.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <random>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;

TEST(ClosedLoop, EstimateConvergesToTheJammerAndGridsHaveTheScenarioShape)
{
  ros::NodeHandle nh, pnh("~");
  std::string scenario;
  double tolerance_m = 6.0, timeout_s = 85.0;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  pnh.param("tolerance_m", tolerance_m, tolerance_m);
  pnh.param("timeout_s", timeout_s, timeout_s);
  // "" for the two nodes, "jammer_localizer/" for the single-process executable.
  std::string prefix;
  pnh.param<std::string>("prefix", prefix, "");
  const auto world = ajl::world::WorldModel::load(scenario);
  const ajl::field::GroundTruth truth = ajl::field::GroundTruth::load(world);
  ASSERT_FALSE(truth.jammers().empty()) << "the scenario has no jammer";
  const auto jammer = truth.jammers().front().position;
  ajl::field::MeasurementSimulator sim(truth.field(), ajl::field::MeasurementParams::fromScenario(world.scenario().measurement),
                                       11);

  ajl::JammerEstimate::ConstPtr estimate;
  nav_msgs::Path::ConstPtr plan;
  long plans = 0;
  ros::Subscriber est_sub = nh.subscribe<ajl::JammerEstimate>(
      prefix + "gp_mapper/estimates", 10, [&](const ajl::JammerEstimate::ConstPtr& m) { estimate = m; });
  ros::Subscriber plan_sub =
      nh.subscribe<nav_msgs::Path>(prefix + "aucb_planner/plan", 10, [&](const nav_msgs::Path::ConstPtr& m) {
    plan = m;
    ++plans;
  });
  ros::Publisher pub = nh.advertise<ajl::RssReading>("rss", 100);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);

  ASSERT_TRUE(ajl_ros_test::publishD0(pub, world, sim)) << "gp_mapper does not subscribe rss";  // D0: 35 readings

  double error = std::numeric_limits<double>::infinity();
  double start_x = std::nan(""), start_y = std::nan(""), moved = 0.0;
  const ros::WallTime start = ros::WallTime::now();
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < timeout_s)
  {
    ros::spinOnce();
    if (tf.canTransform("map", "base_link", ros::Time(0)))
    {
      const auto t = tf.lookupTransform("map", "base_link", ros::Time(0));
      if (std::isnan(start_x))
      {
        start_x = t.transform.translation.x;
        start_y = t.transform.translation.y;
      }
      moved = std::max(moved, std::hypot(t.transform.translation.x - start_x, t.transform.translation.y - start_y));
    }
    if (estimate && estimate->sme_valid)
    {
      error = std::hypot(estimate->sme.x - jammer[0], estimate->sme.y - jammer[1]);
      // Converged: the estimate is close and the robot has driven at least one plan.
      if (error <= tolerance_m && plans >= 2 && moved > 4.0)
        break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(estimate) << "no estimate from gp_mapper";
  EXPECT_LE(error, tolerance_m) << "SME (" << estimate->sme.x << ", " << estimate->sme.y << ") vs jammer ("
                                << jammer[0] << ", " << jammer[1] << ") after " << estimate->readings << " readings";
  EXPECT_GE(plans, 2) << "the planner did not replan after the robot arrived";
  EXPECT_GT(moved, 4.0) << "the robot did not move";
  ROS_INFO_STREAM("closed loop: error " << error << " m after " << (ros::WallTime::now() - start).toSec() << " s, "
                                        << estimate->readings << " readings, " << plans << " plans");

  const auto grid =
      ros::topic::waitForMessage<nav_msgs::OccupancyGrid>(prefix + "gp_mapper/acquisition", nh, ros::Duration(10));
  ASSERT_TRUE(grid);
  EXPECT_EQ(static_cast<int>(grid->info.width), world.geometry().nx);
  EXPECT_EQ(static_cast<int>(grid->info.height), world.geometry().ny);
  EXPECT_EQ(grid->header.frame_id, "map");
  const auto raw =
      ros::topic::waitForMessage<ajl::FloatGrid>(prefix + "gp_mapper/acquisition_raw", nh, ros::Duration(10));
  ASSERT_TRUE(raw);
  EXPECT_EQ(raw->data.size(), world.geometry().cellCount());
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->header.frame_id, "map");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_closed_loop");
  return RUN_ALL_TESTS();
}
