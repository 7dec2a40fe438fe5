// SPDX-License-Identifier: BSD-3-Clause
// rostest: aucb_planner with planner RRTstar publishes a valid cell plan; an unknown planner name fails clearly
// (test_aucb_planner.test).
#include <active_jammer_localization/FloatGrid.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <string>

#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;

namespace
{
/** The acquisition map of the test: a bump on the F cell farthest from the robot, as gp_mapper publishes it. */
ajl::FloatGrid bumpAt(const ajl::world::WorldModel& world, const ajl::world::Cell& peak)
{
  const ajl::world::GridGeometry& g = world.geometry();
  ajl::FloatGrid grid;
  grid.header.frame_id = "map";
  grid.header.stamp = ros::Time::now();
  grid.info.width = static_cast<std::uint32_t>(g.nx);
  grid.info.height = static_cast<std::uint32_t>(g.ny);
  grid.info.resolution = static_cast<float>(g.resolution);
  grid.info.origin.position.x = g.origin_x;
  grid.info.origin.position.y = g.origin_y;
  grid.info.origin.orientation.w = 1.0;
  grid.layer = "acquisition";
  grid.unit = "dBm";
  grid.data.assign(g.cellCount(), std::numeric_limits<double>::quiet_NaN());
  const auto& F = world.feasibleSet();
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const ajl::world::Cell c = F.cell(k);
    const double d2 = (c.i - peak.i) * (c.i - peak.i) + (c.j - peak.j) * (c.j - peak.j);
    grid.data[g.linear(c)] = -90.0 + 30.0 * std::exp(-d2 / 50.0);
  }
  grid.update = 1;
  return grid;
}
}  // namespace

TEST(AucbPlanner, SamplingPlannerPublishesAValidCellPlan)
{
  ros::NodeHandle nh, pnh("~");
  std::string scenario;
  double rx = 0.0, ry = 0.0;
  int measurements = 0;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  pnh.getParam("robot_x", rx);
  pnh.getParam("robot_y", ry);
  pnh.getParam("readings_per_iteration", measurements);
  ajl::world::WorldParams wp;
  wp.build_octree = false;
  const ajl::world::WorldModel world = ajl::world::WorldModel::load(scenario, wp);
  const ajl::world::GridGeometry& g = world.geometry();
  const auto& F = world.feasibleSet();
  const ajl::world::Cell robot = g.cellAt(rx, ry);
  ASSERT_TRUE(F.contains(robot));
  ajl::world::Cell far = robot;
  double best = -1.0;
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const double d = std::hypot(F.cell(k).i - robot.i, F.cell(k).j - robot.j);
    if (d > best)
    {
      best = d;
      far = F.cell(k);
    }
  }
  ASSERT_GT(best, 51.0) << "the test needs a target beyond the default budget of 50 steps";

  tf2_ros::StaticTransformBroadcaster tf_static;
  tf_static.sendTransform(ajl_ros_test::planarTransform("base_link", rx, ry));

  std::mutex mutex;
  nav_msgs::PathConstPtr plan, waypoints;
  ros::Subscriber plan_sub = nh.subscribe<nav_msgs::Path>("aucb_planner/plan", 1, [&](const nav_msgs::PathConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    plan = m;
  });
  ros::Subscriber wp_sub =
      nh.subscribe<nav_msgs::Path>("aucb_planner/waypoints", 1, [&](const nav_msgs::PathConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        waypoints = m;
      });
  ros::Publisher pub = nh.advertise<ajl::FloatGrid>("acquisition", 1, true);
  ASSERT_TRUE(ajl_ros_test::waitUntil([&] { return pub.getNumSubscribers() > 0; }, 30.0)) << "aucb_planner did not subscribe";
  pub.publish(bumpAt(world, far));
  ASSERT_TRUE(ajl_ros_test::waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return plan && waypoints;
      },
      30.0))
      << "no plan from aucb_planner (planner RRTstar)";

  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(plan->header.frame_id, "map");
  ASSERT_GE(plan->poses.size(), 2u);
  std::vector<ajl::world::Cell> cells;
  for (const auto& p : plan->poses)
  {
    const ajl::world::Cell c = g.cellAt(p.pose.position.x, p.pose.position.y);
    EXPECT_TRUE(F.contains(c)) << "plan leaves F at (" << c.i << ", " << c.j << ")";
    // Poses are cell centres.
    EXPECT_NEAR(p.pose.position.x, g.centerX(c.i), 1e-9);
    EXPECT_NEAR(p.pose.position.y, g.centerY(c.j), 1e-9);
    cells.push_back(c);
  }
  EXPECT_EQ(cells.front(), robot);
  for (std::size_t k = 1; k < cells.size(); ++k)
    EXPECT_TRUE(ajl::world::stepAllowed(g, world.obstacleMask(), cells[k - 1], cells[k]))
        << "step " << k << ": (" << cells[k - 1].i << ", " << cells[k - 1].j << ") -> (" << cells[k].i << ", "
        << cells[k].j << ") is not an 8-neighbour move without corner cutting";
  // budget_steps: .inf reached the node: the plan is not cut at 50 steps.
  EXPECT_GT(plan->poses.size(), 51u);
  ASSERT_EQ(waypoints->poses.size(), static_cast<std::size_t>(measurements));
  EXPECT_EQ(g.cellAt(waypoints->poses.back().pose.position.x, waypoints->poses.back().pose.position.y), cells.back());
  EXPECT_EQ(waypoints->header.stamp, plan->header.stamp);
}

TEST(AucbPlanner, UnknownPlannerNameStopsTheNodeClearly)
{
  ros::NodeHandle pnh("~");
  std::string scenario;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  const std::string dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const std::string exe = dir + "/aucb_planner";
  ASSERT_TRUE(std::filesystem::exists(exe)) << exe;
  const std::string cmd = exe + " __name:=aucb_planner_bad _scenario:=" + scenario + " _planner:=RRTStarr 2>&1";
  FILE* out = popen(cmd.c_str(), "r");
  ASSERT_NE(out, nullptr);
  std::string text;
  char buf[512];
  while (fgets(buf, sizeof buf, out) != nullptr)
    text += buf;
  const int status = pclose(out);
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_NE(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("/aucb_planner_bad/planner"), std::string::npos) << text;
  EXPECT_NE(text.find("\"RRTStarr\""), std::string::npos) << text;
  for (const char* known : {"AUCBStar", "RRTstar", "PRMstar", "LazyPRMstar", "BITstar"})
    EXPECT_NE(text.find(known), std::string::npos) << known << " not listed in: " << text;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_aucb_planner");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
