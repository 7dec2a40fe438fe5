// SPDX-License-Identifier: BSD-3-Clause
// rostest: the map publisher latches a grid with the expected size and obstacle count, and building markers.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>

namespace
{
template <typename Msg>
typename Msg::ConstPtr waitLatched(const std::string& topic, double timeout_s)
{
  // Subscribing after the publisher has sent proves the message is latched.
  ros::NodeHandle nh;
  return ros::topic::waitForMessage<Msg>(topic, nh, ros::Duration(timeout_s));
}
}  // namespace

TEST(MapPublisher, LatchesGridWithExpectedSizeAndObstacles)
{
  ros::NodeHandle pnh("~");
  int width = 0, height = 0, obstacles = 0;
  double resolution = 0.0;
  std::string frame;
  ASSERT_TRUE(pnh.getParam("expected_width", width));
  ASSERT_TRUE(pnh.getParam("expected_height", height));
  ASSERT_TRUE(pnh.getParam("expected_resolution", resolution));
  ASSERT_TRUE(pnh.getParam("expected_obstacles", obstacles));
  pnh.param<std::string>("expected_frame", frame, "map");

  ros::Duration(1.0).sleep();  // let the node publish before we subscribe
  const auto grid = waitLatched<nav_msgs::OccupancyGrid>("map", 30.0);
  ASSERT_TRUE(grid) << "no latched message on map";
  EXPECT_EQ(static_cast<int>(grid->info.width), width);
  EXPECT_EQ(static_cast<int>(grid->info.height), height);
  EXPECT_NEAR(grid->info.resolution, resolution, 1e-6);
  EXPECT_EQ(grid->header.frame_id, frame);
  ASSERT_EQ(grid->data.size(), static_cast<std::size_t>(width * height));
  const auto occupied = std::count_if(grid->data.begin(), grid->data.end(), [](int8_t v) { return v > 50; });
  const auto unknown = std::count_if(grid->data.begin(), grid->data.end(), [](int8_t v) { return v < 0; });
  EXPECT_EQ(occupied, obstacles);
  EXPECT_EQ(unknown, 0);
  EXPECT_NEAR(grid->info.origin.position.x, 0.0, 1e-9);
}

TEST(MapPublisher, LatchesBuildingMarkers)
{
  const auto markers = waitLatched<visualization_msgs::MarkerArray>("map_publisher/buildings", 30.0);
  ASSERT_TRUE(markers) << "no latched message on map_publisher/buildings";
  std::size_t cubes = 0;
  for (const auto& m : markers->markers)
    if (m.type == visualization_msgs::Marker::CUBE_LIST)
    {
      cubes += m.points.size();
      EXPECT_EQ(m.points.size(), m.colors.size());
    }
  EXPECT_GT(cubes, 0u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_map_publisher");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
