// SPDX-License-Identifier: BSD-3-Clause
// rostest: gp_mapper + aucb_planner interfaces on maps/tiny_canyon with a fixed robot pose (test_gp_mapper.test).
#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/GridScale.h>
#include <active_jammer_localization/JammerEstimate.h>
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/NextWaypoints.h>
#include <active_jammer_localization/RssReading.h>
#include <active_jammer_localization/Save.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;

namespace
{
using ajl_ros_test::call;
using ajl_ros_test::expectSamePoses;
using ajl_ros_test::Latest;
using ajl_ros_test::waitUntil;
using ajl_ros_test::waypointsOfUpdate;

ajl::RssReading reading(double x, double y, double rss, const std::string& frame = "map", double variance = 2.5)
{
  ajl::RssReading r;
  r.header.frame_id = frame;
  r.header.stamp = ros::Time::now();
  r.position.x = x;
  r.position.y = y;
  r.position.z = 1.5;
  r.rss_dbm = rss;
  r.variance = variance;
  return r;
}

/** The shared state of the test cases, built once. */
struct Fixture
{
  Fixture()
    : status("gp_mapper/status"), markers("gp_mapper/markers"), raw("gp_mapper/acquisition_raw")
  {
    ros::NodeHandle pnh("~");
    pnh.getParam("scenario", scenario);
    pnh.getParam("save_path", save_path);
    world = ajl::world::WorldModel::load(scenario);
    sim = std::make_unique<ajl::field::MeasurementSimulator>(
        ajl::field::GroundTruth::load(world).field(), ajl::field::MeasurementParams::fromScenario(world.scenario().measurement), 7);
    broadcastStaticFrames();
    ros::NodeHandle nh;
    pub = nh.advertise<ajl::RssReading>("readings", 100);
    waitUntil([&] { return pub.getNumSubscribers() > 0 && status.get(); }, 30.0);
    // D0: 35 "crowdsourced" readings at distinct random cells of F (seeded).
    std::mt19937 rng(3);
    const auto& F = world.feasibleSet();
    std::uniform_int_distribution<int> pick(0, static_cast<int>(F.size()) - 1);
    for (int k = 0; k < 35; ++k)
    {
      const ajl::world::Cell c = F.cell(static_cast<std::size_t>(pick(rng)));
      const auto r = sim->readCell(c);
      d0.push_back(reading(r.x, r.y, r.rss_dbm));
      d0.back().position.x = world.geometry().centerX(c.i);
      d0.back().position.y = world.geometry().centerY(c.j);
    }
  }

  void broadcastStaticFrames()
  {
    tf_static.sendTransform({ajl_ros_test::planarTransform("base_link", 35.0, 1.0),
                             ajl_ros_test::planarTransform("test_sensor", 10.0, 0.0, M_PI / 2)});
  }

  void publishD0()
  {
    for (const auto& r : d0)
      pub.publish(r);
  }

  tf2_ros::StaticTransformBroadcaster tf_static;
  std::string scenario, save_path;
  ajl::world::WorldModel world;
  std::unique_ptr<ajl::field::MeasurementSimulator> sim;
  ros::Publisher pub;
  std::vector<ajl::RssReading> d0;
  Latest<ajl::MapperStatus> status;
  Latest<visualization_msgs::MarkerArray> markers;
  Latest<ajl::FloatGrid> raw;
};

Fixture* fx = nullptr;

}  // namespace

TEST(GpMapper, RejectsBadReadingsCountsThemAndKeepsRunning)
{
  ASSERT_TRUE(fx->status.get()) << "no gp_mapper/status";
  fx->pub.publish(reading(std::nan(""), 0.0, -60.0));
  fx->pub.publish(reading(0.0, 0.0, std::nan("")));
  fx->pub.publish(reading(1000.0, 1000.0, -60.0));
  fx->pub.publish(reading(0.0, 0.0, -60.0, "no_such_frame"));
  ASSERT_TRUE(waitUntil(
      [&] {
        const auto s = fx->status.get();
        return s->rejected_nonfinite == 2 && s->rejected_off_map == 1 && s->rejected_transform == 1;
      },
      30.0))
      << "rejections not counted: nonfinite " << fx->status.get()->rejected_nonfinite << ", off map "
      << fx->status.get()->rejected_off_map << ", transform " << fx->status.get()->rejected_transform;
  EXPECT_EQ(fx->status.get()->accepted, 0u);

  // Still running: the valid readings are accepted and produce updates.
  fx->publishD0();
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->readings == 35 && fx->status.get()->pending == 0; }, 60.0))
      << "readings in the model: " << fx->status.get()->readings;
  EXPECT_EQ(fx->status.get()->accepted, 35u);
  EXPECT_EQ(fx->status.get()->updates, 33u);  // min_batch 1, min_readings 3
  EXPECT_EQ(fx->status.get()->rejected_nonfinite, 2u);
}

TEST(GpMapper, RefusesStaleFutureDuplicatedAndBadVarianceReadings)
{
  const ajl::MapperStatus before = *fx->status.get();
  ASSERT_GT(before.accepted, 0u) << "runs after the D0 of the test above";
  ajl::RssReading old = reading(5.0, 1.0, -60.0);
  old.header.stamp = ros::Time::now() - ros::Duration(1000.0);  // max_reading_age 300 s
  ajl::RssReading ahead = reading(5.0, 1.0, -60.0);
  ahead.header.stamp = ros::Time::now() + ros::Duration(60.0);  // max_reading_future 5 s
  fx->pub.publish(old);
  fx->pub.publish(ahead);
  fx->pub.publish(reading(5.0, 1.0, -60.0, "map", -1.0));
  fx->pub.publish(reading(5.0, 1.0, -60.0, "map", std::numeric_limits<double>::infinity()));
  fx->pub.publish(fx->d0.front());  // accepted in the test above: a bag played twice
  fx->pub.publish(fx->d0.back());
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->received == before.received + 6; }, 30.0));
  const ajl::MapperStatus s = *fx->status.get();
  EXPECT_EQ(s.rejected_stamp, before.rejected_stamp + 2);
  EXPECT_EQ(s.rejected_variance, before.rejected_variance + 2);
  EXPECT_EQ(s.rejected_duplicate, before.rejected_duplicate + 2);
  EXPECT_EQ(s.accepted, before.accepted);
  EXPECT_EQ(s.rejected, s.rejected_nonfinite + s.rejected_variance + s.rejected_off_map + s.rejected_transform +
                            s.rejected_stamp + s.rejected_duplicate);
  EXPECT_EQ(s.received, s.accepted + s.rejected);

  // NaN variance means "not reported" (RssReading.msg): accepted with the nominal noise, and counted.
  const auto cell = fx->world.feasibleSet().cell(0);
  ajl::RssReading unreported = reading(fx->world.geometry().centerX(cell.i), fx->world.geometry().centerY(cell.j),
                                       fx->sim->expected(cell), "map", std::nan(""));
  fx->pub.publish(unreported);
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->readings == before.readings + 1; }, 30.0));
  EXPECT_EQ(fx->status.get()->variance_not_reported, before.variance_not_reported + 1);
  fx->d0.push_back(unreported);  // in the model now: the replays below send it again
}

TEST(GpMapper, AMissingScenarioIsAClearErrorNotACrash)
{
  const std::string dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const std::string exe = dir + "/gp_mapper";
  ASSERT_TRUE(std::filesystem::exists(exe)) << exe;
  const std::string err = ::testing::TempDir() + "/ajl_test_gp_mapper_missing_scenario.err";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0)
  {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    execl(exe.c_str(), exe.c_str(), "__name:=gp_mapper_missing_scenario", "_scenario:=/no/such/scenario_dir",
          "_log_readings:=false", static_cast<char*>(nullptr));
    _exit(127);
  }
  int wstatus = 0;
  const bool exited = waitUntil([&] { return waitpid(pid, &wstatus, WNOHANG) == pid; }, 60.0);
  if (!exited)
  {
    kill(pid, SIGKILL);
    waitpid(pid, &wstatus, 0);
  }
  ASSERT_TRUE(exited) << "gp_mapper kept running with a missing scenario";
  ASSERT_TRUE(WIFEXITED(wstatus)) << "gp_mapper died of signal " << WTERMSIG(wstatus);
  EXPECT_NE(WEXITSTATUS(wstatus), 0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("/no/such/scenario_dir"), std::string::npos) << text;
}

TEST(GpMapper, PublishesGridsWithExpectedSizesAndFrames)
{
  ros::NodeHandle pnh("~");
  int width = 0, height = 0;
  std::string frame;
  ASSERT_TRUE(pnh.getParam("expected_width", width));
  ASSERT_TRUE(pnh.getParam("expected_height", height));
  pnh.param<std::string>("expected_frame", frame, "map");
  ros::NodeHandle nh;
  for (const char* layer : {"mean", "stddev", "acquisition"})
  {
    const auto grid =
        ros::topic::waitForMessage<nav_msgs::OccupancyGrid>(std::string("gp_mapper/") + layer, nh, ros::Duration(20));
    ASSERT_TRUE(grid) << layer;
    EXPECT_EQ(static_cast<int>(grid->info.width), width) << layer;
    EXPECT_EQ(static_cast<int>(grid->info.height), height) << layer;
    EXPECT_EQ(grid->header.frame_id, frame) << layer;
    ASSERT_EQ(grid->data.size(), static_cast<std::size_t>(width * height));
    const auto unknown = std::count(grid->data.begin(), grid->data.end(), static_cast<int8_t>(-1));
    EXPECT_EQ(static_cast<std::size_t>(unknown), grid->data.size() - fx->world.feasibleSet().size()) << layer;
    EXPECT_TRUE(std::all_of(grid->data.begin(), grid->data.end(), [](int8_t v) { return v >= -1 && v <= 100; }));
    const auto scale =
        ros::topic::waitForMessage<ajl::GridScale>(std::string("gp_mapper/") + layer + "_scale", nh, ros::Duration(20));
    ASSERT_TRUE(scale) << layer;
    EXPECT_LE(scale->min, scale->max) << layer;
  }
  const auto raw = fx->raw.get();
  ASSERT_TRUE(raw);
  EXPECT_EQ(raw->header.frame_id, frame);
  ASSERT_EQ(raw->data.size(), static_cast<std::size_t>(width * height));
  const auto nan = std::count_if(raw->data.begin(), raw->data.end(), [](double v) { return std::isnan(v); });
  EXPECT_EQ(static_cast<std::size_t>(nan), raw->data.size() - fx->world.feasibleSet().size());
  const auto est = ros::topic::waitForMessage<ajl::JammerEstimate>("gp_mapper/estimates", nh, ros::Duration(20));
  ASSERT_TRUE(est);
  EXPECT_TRUE(est->sme_valid);
  EXPECT_TRUE(est->boe_valid);
  EXPECT_EQ(est->header.frame_id, frame);
  const auto plan = ros::topic::waitForMessage<nav_msgs::Path>("aucb_planner/plan", nh, ros::Duration(20));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->header.frame_id, frame);
}

TEST(GpMapper, TransformsReadingsFromAnotherFrame)
{
  // test_sensor = map translated by (10, 0) and rotated by +90 deg: (2, 3) in test_sensor is (7, 2) in map.
  const std::uint32_t before = fx->status.get()->readings;
  const auto cell = fx->world.geometry().cellAt(7.0, 2.0);
  ASSERT_TRUE(fx->world.feasibleSet().contains(cell));
  fx->pub.publish(reading(2.0, 3.0, fx->sim->expected(cell), "test_sensor"));
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->readings == before + 1; }, 30.0));
  fx->d0.push_back(reading(7.0, 2.0, fx->sim->expected(cell)));  // the same reading in the map frame, for replays
  ASSERT_TRUE(waitUntil(
      [&] {
        const auto m = fx->markers.get();
        if (!m)
          return false;
        for (const auto& mk : m->markers)
          if (mk.ns == "readings" && mk.points.size() == before + 1)
            return std::abs(mk.points.back().x - 7.0) < 1e-6 && std::abs(mk.points.back().y - 2.0) < 1e-6;
        return false;
      },
      20.0))
      << "the transformed reading is not at (7, 2) in the map frame";
}

TEST(GpMapper, ResetSaveLoadAndRestartGiveTheSameNextWaypoints)
{
  const std::uint32_t updates = fx->status.get()->updates;
  ajl::NextWaypoints::Response before;
  ASSERT_TRUE(waypointsOfUpdate("aucb_planner", updates, before)) << "planner did not plan from update " << updates;

  ajl::Save save;
  ASSERT_TRUE(call("gp_mapper/save", save));
  ASSERT_TRUE(save.response.success) << save.response.message;
  EXPECT_EQ(save.response.readings, fx->status.get()->readings);
  ASSERT_TRUE(std::filesystem::exists(save.response.path));

  // Reset, then load the save file: the same model, so the same plan.
  std_srvs::Trigger reset;
  ASSERT_TRUE(call("gp_mapper/reset", reset));
  ASSERT_TRUE(reset.response.success);
  std_srvs::Trigger reset_planner;
  ASSERT_TRUE(call("aucb_planner/reset", reset_planner));
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->readings == 0 && fx->status.get()->updates == 0; }, 10.0));
  ajl::Save load;
  load.request.path = save.response.path;
  ASSERT_TRUE(call("gp_mapper/load", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  ajl::NextWaypoints::Response loaded;
  ASSERT_TRUE(waypointsOfUpdate("aucb_planner", updates, loaded));
  expectSamePoses(before.waypoints, loaded.waypoints, "waypoints after load");
  expectSamePoses(before.plan, loaded.plan, "plan after load");

  // Reset, then the same readings again through the topic.
  ASSERT_TRUE(call("gp_mapper/reset", reset));
  ASSERT_TRUE(call("aucb_planner/reset", reset_planner));
  ASSERT_TRUE(waitUntil([&] { return fx->status.get()->readings == 0; }, 10.0));
  fx->publishD0();
  ajl::NextWaypoints::Response refed;
  ASSERT_TRUE(waypointsOfUpdate("aucb_planner", updates, refed));
  expectSamePoses(before.waypoints, refed.waypoints, "waypoints after reset + same readings");

  // A restarted process resuming from the save file.
  const std::string dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const std::string exe = dir + "/gp_mapper";
  ASSERT_TRUE(std::filesystem::exists(exe)) << exe;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0)
  {
    const std::string scenario = "_scenario:=" + fx->scenario;
    const std::string resume = "_resume_from:=" + save.response.path;
    execl(exe.c_str(), exe.c_str(), "__name:=gp_mapper_resumed", scenario.c_str(), resume.c_str(),
          "_reading_log:=/tmp/ajl_test_gp_mapper_resumed.csv", "_min_batch:=1", "_min_readings:=3", "_batching:=fixed",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ajl::NextWaypoints::Response resumed;
  const bool ok = waypointsOfUpdate("aucb_planner_resumed", updates, resumed);
  kill(pid, SIGINT);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  ASSERT_TRUE(ok) << "the planner of the restarted gp_mapper did not plan from update " << updates;
  expectSamePoses(before.waypoints, resumed.waypoints, "waypoints after restart");
  expectSamePoses(before.plan, resumed.plan, "plan after restart");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_gp_mapper");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Fixture fixture;
  fx = &fixture;
  const int rc = RUN_ALL_TESTS();
  fx = nullptr;
  spinner.stop();
  return rc;
}
