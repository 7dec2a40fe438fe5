// SPDX-License-Identifier: BSD-3-Clause
// rostest (test_jammer_estimates.test): gp_mapper publishes every jammer of its list (~estimates, ~jammers, markers,
// ~status) for the readings of two jammers.
#include <active_jammer_localization/JammerEstimate.h>
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/RssReading.h>
#include <geometry_msgs/PoseArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;
using ajl_ros_test::Latest;
using ajl_ros_test::waitUntil;

namespace
{
struct Source
{
  double x, y;
};

/** Two equal jammers, free-space decay from -30 dBm at 1 m, summed in mW, never below the floor. */
double fieldAt(const std::vector<Source>& sources, double x, double y, double floor_dbm)
{
  double mw = 0.0;
  for (const Source& s : sources)
    mw += std::pow(10.0, (-30.0 - 20.0 * std::log10(std::max(1.0, std::hypot(x - s.x, y - s.y)))) / 10.0);
  return std::max(10.0 * std::log10(mw), floor_dbm);
}

/** Whether one of the points is within tol_m of (x, y). */
template <typename Points>
bool near(const Points& points, double x, double y, double tol_m)
{
  for (const auto& p : points)
    if (std::hypot(p.x - x, p.y - y) <= tol_m)
      return true;
  return false;
}
}  // namespace

TEST(JammerEstimates, BothJammersArePublished)
{
  ros::NodeHandle pnh("~");
  std::string scenario;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  const ajl::world::WorldModel world = ajl::world::WorldModel::load(scenario);
  const auto& F = world.feasibleSet();
  const auto& g = world.geometry();
  const double floor_dbm = world.scenario().measurement.floor_dbm.value_or(-200.0);

  // The two street cells farthest apart (the free-space envelope of one is far below the other there).
  std::size_t a = 0, b = 0;
  double best = -1.0;
  for (std::size_t p = 0; p < F.size(); ++p)
    for (std::size_t q = p + 1; q < F.size(); ++q)
    {
      const double d = std::hypot(g.centerX(F.cell(p).i) - g.centerX(F.cell(q).i),
                                  g.centerY(F.cell(p).j) - g.centerY(F.cell(q).j));
      if (d > best)
      {
        best = d;
        a = p;
        b = q;
      }
    }
  const std::vector<Source> sources = {{g.centerX(F.cell(a).i), g.centerY(F.cell(a).j)},
                                       {g.centerX(F.cell(b).i), g.centerY(F.cell(b).j)}};

  Latest<ajl::MapperStatus> status("gp_mapper/status");
  Latest<ajl::JammerEstimate> estimates("gp_mapper/estimates");
  Latest<geometry_msgs::PoseArray> poses("gp_mapper/jammers");
  Latest<visualization_msgs::MarkerArray> markers("gp_mapper/markers");
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<ajl::RssReading>("readings", 2000);
  ASSERT_TRUE(waitUntil([&] { return pub.getNumSubscribers() > 0 && status.get(); }, 30.0));

  // Readings at 300 seeded street cells plus every street cell within 4 m of a source.
  std::mt19937 rng(9);
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const double x = g.centerX(F.cell(k).i), y = g.centerY(F.cell(k).j);
    if (near(sources, x, y, 4.0))
      cells.push_back(k);
  }
  std::uniform_int_distribution<std::size_t> pick(0, F.size() - 1);
  for (int k = 0; k < 300; ++k)
    cells.push_back(pick(rng));
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t k : cells)
  {
    ajl::RssReading m;
    m.header.frame_id = "map";
    m.header.stamp = ros::Time::now();
    m.position.x = g.centerX(F.cell(k).i);
    m.position.y = g.centerY(F.cell(k).j);
    m.position.z = 1.5;
    m.rss_dbm = fieldAt(sources, m.position.x, m.position.y, floor_dbm) + noise(rng);
    pub.publish(m);
    ros::WallDuration(0.002).sleep();
  }
  const auto n = static_cast<std::uint32_t>(cells.size());
  ASSERT_TRUE(waitUntil(
      [&] {
        const auto s = status.get();
        return s && s->received == n && s->readings == n && s->queued == 0 && s->pending == 0 && s->updates > 0;
      },
      90.0))
      << "gp_mapper did not take the " << n << " readings";
  ASSERT_TRUE(waitUntil(
      [&] {
        const auto e = estimates.get();
        return e && e->readings == status.get()->readings && poses.get() && markers.get();
      },
      30.0));

  const auto e = estimates.get();
  ASSERT_EQ(e->jammers.size(), 2u) << "jammers in ~estimates";
  std::vector<geometry_msgs::Point> boes;
  for (const auto& j : e->jammers)
  {
    boes.push_back(j.boe);
    EXPECT_TRUE(std::isfinite(j.peak_dbm));
    EXPECT_GE(j.confidence, 0.0);
    EXPECT_LE(j.confidence, 1.0);
  }
  for (const Source& s : sources)
    EXPECT_TRUE(near(boes, s.x, s.y, 3.0)) << "no estimate within 3 m of the jammer at (" << s.x << ", " << s.y << ")";
  EXPECT_DOUBLE_EQ(e->jammers.front().boe.x, e->boe.x);  // the first has the single estimate's BOE
  EXPECT_DOUBLE_EQ(e->jammers.front().boe.y, e->boe.y);
  EXPECT_EQ(status.get()->jammers, 2u);

  const auto p = poses.get();
  ASSERT_EQ(p->poses.size(), 2u);
  EXPECT_EQ(p->header.frame_id, "map");
  for (const Source& s : sources)
  {
    std::vector<geometry_msgs::Point> at;
    for (const auto& q : p->poses)
      at.push_back(q.position);
    EXPECT_TRUE(near(at, s.x, s.y, 3.0)) << "~jammers lacks the jammer at (" << s.x << ", " << s.y << ")";
  }
  int cylinders = 0;
  EXPECT_TRUE(waitUntil(
      [&] {
        cylinders = 0;
        for (const auto& m : markers.get()->markers)
          cylinders += m.ns == "jammers" ? 1 : 0;
        return cylinders == 2;
      },
      10.0))
      << "one `jammers` marker per jammer, got " << cylinders;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_jammer_estimates");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
