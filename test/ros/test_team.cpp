// SPDX-License-Identifier: BSD-3-Clause
// rostest (test_team.test): three simulated robots share one gp_mapper; they never drive to the same target, each
// plans and drives, and the team converges on the jammer.
#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/JammerEstimate.h>
#include <active_jammer_localization/RssReading.h>
#include <geometry_msgs/PointStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;

TEST(Team, ThreeRobotsNeverShareATargetAndConvergeOnTheJammer)
{
  ros::NodeHandle nh, pnh("~");
  std::string scenario;
  double tolerance_m = 6.0, near_m = 20.0, timeout_s = 100.0;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  pnh.param("tolerance_m", tolerance_m, tolerance_m);
  pnh.param("near_m", near_m, near_m);
  pnh.param("timeout_s", timeout_s, timeout_s);
  const auto world = ajl::world::WorldModel::load(scenario);
  const ajl::field::GroundTruth truth = ajl::field::GroundTruth::load(world);
  ASSERT_FALSE(truth.jammers().empty());
  const auto jammer = truth.jammers().front().position;
  ajl::field::MeasurementSimulator sim(truth.field(),
                                       ajl::field::MeasurementParams::fromScenario(world.scenario().measurement), 11);
  const auto& g = world.geometry();
  constexpr int kRobots = 3;

  // The newest target of every robot; a new one must differ from the others' current ones.
  std::array<std::optional<ajl::world::Cell>, kRobots> target;
  std::array<long, kRobots> plans{}, maps{};
  long shared = 0;
  std::string shared_what;
  std::vector<ros::Subscriber> subs;
  for (int k = 0; k < kRobots; ++k)
  {
    const std::string robot = "robot_" + std::to_string(k);
    subs.push_back(nh.subscribe<geometry_msgs::PointStamped>(
        robot + "/target", 10, [&, k](const geometry_msgs::PointStamped::ConstPtr& m) {
          const ajl::world::Cell c = g.cellAt(m->point.x, m->point.y);
          for (int o = 0; o < kRobots; ++o)
            if (o != k && target[o] && *target[o] == c)
            {
              ++shared;
              std::ostringstream ss;
              ss << "robot_" << k << " and robot_" << o << " at (" << m->point.x << ", " << m->point.y << ")";
              shared_what = ss.str();
            }
          target[k] = c;
        }));
    subs.push_back(nh.subscribe<nav_msgs::Path>(robot + "/plan", 10,
                                                [&, k](const nav_msgs::Path::ConstPtr&) { ++plans[k]; }));
    subs.push_back(nh.subscribe<ajl::FloatGrid>(robot + "/acquisition_raw", 10,
                                                [&, k](const ajl::FloatGrid::ConstPtr& m) {
                                                  EXPECT_TRUE(m->has_target);
                                                  EXPECT_TRUE(m->data.empty());  // compact: float32 over F
                                                  EXPECT_EQ(m->feasible32.size(), world.feasibleSet().size());
                                                  ++maps[k];
                                                }));
  }
  ajl::JammerEstimate::ConstPtr estimate;
  subs.push_back(nh.subscribe<ajl::JammerEstimate>("gp_mapper/estimates", 10,
                                                   [&](const ajl::JammerEstimate::ConstPtr& m) { estimate = m; }));
  ros::Publisher pub = nh.advertise<ajl::RssReading>("rss", 100);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);

  ASSERT_TRUE(ajl_ros_test::publishD0(pub, world, sim)) << "gp_mapper does not subscribe rss";  // D0: 35 readings

  std::array<double, kRobots> start_x, start_y, moved{}, nearest;
  start_x.fill(std::nan(""));
  nearest.fill(std::numeric_limits<double>::infinity());
  double error = std::numeric_limits<double>::infinity();
  const ros::WallTime start = ros::WallTime::now();
  auto converged = [&] {
    for (int k = 0; k < kRobots; ++k)
      if (plans[k] < 2 || moved[k] <= 4.0 || nearest[k] > near_m)
        return false;
    return error <= tolerance_m;
  };
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < timeout_s && !converged())
  {
    ros::spinOnce();
    for (int k = 0; k < kRobots; ++k)
    {
      const std::string frame = "robot_" + std::to_string(k) + "/base_link";
      if (!tf.canTransform("map", frame, ros::Time(0)))
        continue;
      const auto t = tf.lookupTransform("map", frame, ros::Time(0));
      const double x = t.transform.translation.x, y = t.transform.translation.y;
      if (std::isnan(start_x[k]))
      {
        start_x[k] = x;
        start_y[k] = y;
      }
      moved[k] = std::max(moved[k], std::hypot(x - start_x[k], y - start_y[k]));
      nearest[k] = std::min(nearest[k], std::hypot(x - jammer[0], y - jammer[1]));
    }
    if (estimate && estimate->boe_valid)
      error = std::hypot(estimate->boe.x - jammer[0], estimate->boe.y - jammer[1]);
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(shared, 0) << "robots drove to the same target: " << shared_what;
  ASSERT_TRUE(estimate) << "no estimate from gp_mapper";
  EXPECT_LE(error, tolerance_m) << "BOE (" << estimate->boe.x << ", " << estimate->boe.y << ") vs jammer (" << jammer[0]
                                << ", " << jammer[1] << ") after " << estimate->readings << " readings";
  for (int k = 0; k < kRobots; ++k)
  {
    EXPECT_GT(maps[k], 0) << "robot_" << k << " got no map";
    EXPECT_GE(plans[k], 2) << "robot_" << k << " did not replan";
    EXPECT_GT(moved[k], 4.0) << "robot_" << k << " did not move";
    EXPECT_LE(nearest[k], near_m) << "robot_" << k << " never came near the jammer";
  }
  ROS_INFO_STREAM("team: BOE error " << error << " m after " << (ros::WallTime::now() - start).toSec() << " s, "
                                     << estimate->readings << " readings, plans " << plans[0] << "/" << plans[1] << "/"
                                     << plans[2] << ", nearest " << nearest[0] << "/" << nearest[1] << "/"
                                     << nearest[2] << " m");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_team");
  return RUN_ALL_TESTS();
}
