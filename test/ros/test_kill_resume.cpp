// SPDX-License-Identifier: BSD-3-Clause
// rostest (test_kill_resume.test): kill -9 gp_mapper and jammer_localizer mid-run; respawn + resume_from must keep
// every accepted reading and give the next waypoints and estimates of an uninterrupted twin fed the same readings.
#include <active_jammer_localization/JammerEstimate.h>
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/RssReading.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <signal.h>
#include <sys/types.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/world/world_model.h"
#include "ros_test_support.h"

namespace ajl = active_jammer_localization;
using ajl_ros_test::expectSamePoses;
using ajl_ros_test::Latest;
using ajl_ros_test::waitUntil;
using ajl_ros_test::waypointsOfUpdate;

namespace
{
/** One localizer as the test sees it: its ROS node, its mapper namespace and its planner. */
struct Localizer
{
  Localizer(const std::string& node_name, const std::string& mapper_ns, const std::string& planner_ns)
    : node(node_name), planner(planner_ns), status(mapper_ns + "/status"), estimates(mapper_ns + "/estimates")
  {
  }
  std::string node;
  std::string planner;
  Latest<ajl::MapperStatus> status;
  Latest<ajl::JammerEstimate> estimates;
};

/** Call an XML-RPC method of a running node (ROS slave API). @return false while it is not registered or answering */
bool callNode(const std::string& node, const std::string& method, XmlRpc::XmlRpcValue& value)
{
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false) ||
      payload.getType() != XmlRpc::XmlRpcValue::TypeString)
    return false;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port))
    return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, response;
  request[0] = ros::this_node::getName();
  if (!client.execute(method.c_str(), request, response) || client.isFault() ||
      response.getType() != XmlRpc::XmlRpcValue::TypeArray || response.size() < 3)
    return false;
  value = response[2];
  return true;
}

/** The pid of a running node (getPid); -1 while it is not registered or not answering. */
int pidOf(const std::string& node)
{
  XmlRpc::XmlRpcValue pid;
  return callNode(node, "getPid", pid) && pid.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(pid) : -1;
}

/** Whether the node's subscription of `topic` is connected to this test's publisher (getBusInfo): only then does a
 *  published message reach it. */
bool connectedToUs(const std::string& node, const std::string& topic)
{
  XmlRpc::XmlRpcValue info;
  if (!callNode(node, "getBusInfo", info) || info.getType() != XmlRpc::XmlRpcValue::TypeArray)
    return false;
  for (int k = 0; k < info.size(); ++k)
  {
    XmlRpc::XmlRpcValue& c = info[k];  // [id, publisher's XML-RPC URI, direction, transport, topic, connected, ...]
    if (c.getType() == XmlRpc::XmlRpcValue::TypeArray && c.size() >= 6 &&
        c[1].getType() == XmlRpc::XmlRpcValue::TypeString && c[2].getType() == XmlRpc::XmlRpcValue::TypeString &&
        c[4].getType() == XmlRpc::XmlRpcValue::TypeString && static_cast<std::string>(c[1]) == ros::XMLRPCManager::instance()->getServerURI() &&
        static_cast<std::string>(c[2]) == "i" && static_cast<std::string>(c[4]) == topic &&
        (c[5].getType() != XmlRpc::XmlRpcValue::TypeBoolean || static_cast<bool>(c[5])))
      return true;
  }
  return false;
}

bool caughtUp(const Localizer& l, std::uint32_t accepted, std::uint32_t updates)
{
  const auto s = l.status.get();
  return s && s->accepted == accepted && s->readings == accepted && s->queued == 0 && s->pending == 0 &&
         s->updates == updates;
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(KillResume, RespawnedNodesKeepEveryReadingAndPlanAsAnUninterruptedRun)
{
  ros::NodeHandle pnh("~");
  std::string scenario, log_mapper, log_single;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  ASSERT_TRUE(pnh.getParam("log_mapper", log_mapper));
  ASSERT_TRUE(pnh.getParam("log_single", log_single));
  const ajl::world::WorldModel world = ajl::world::WorldModel::load(scenario);
  ajl::field::MeasurementSimulator sim(ajl::field::GroundTruth::load(world).field(),
                                       ajl::field::MeasurementParams::fromScenario(world.scenario().measurement), 11);

  tf2_ros::StaticTransformBroadcaster tf_static;
  tf_static.sendTransform(ajl_ros_test::planarTransform("base_link", 35.0, 1.0));  // the robot stands on (35, 1)

  Localizer mapper("/gp_mapper", "gp_mapper", "aucb_planner");
  Localizer mapper_ref("/gp_mapper_ref", "gp_mapper_ref", "aucb_planner_ref");
  Localizer single("/jammer_localizer", "jammer_localizer/gp_mapper", "jammer_localizer/aucb_planner");
  Localizer single_ref("/jammer_localizer_ref", "jammer_localizer_ref/gp_mapper", "jammer_localizer_ref/aucb_planner");
  const std::vector<Localizer*> all = {&mapper, &mapper_ref, &single, &single_ref};
  const std::vector<std::pair<Localizer*, std::string>> victims = {{&mapper, log_mapper}, {&single, log_single}};

  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<ajl::RssReading>("readings", 1000);
  ASSERT_TRUE(waitUntil(
      [&] {
        for (const Localizer* l : all)
          if (!l->status.get())
            return false;
        return pub.getNumSubscribers() >= all.size();
      },
      60.0))
      << "the four localizers did not come up";

  // 50 readings at seeded random cells of F, in the map frame; 30 before the kill, 20 after.
  std::mt19937 rng(5);
  const auto& F = world.feasibleSet();
  std::uniform_int_distribution<int> pick(0, static_cast<int>(F.size()) - 1);
  std::vector<ajl::RssReading> readings;
  for (int k = 0; k < 50; ++k)
  {
    const ajl::world::Cell c = F.cell(static_cast<std::size_t>(pick(rng)));
    const ajl::world::Reading r = sim.readCell(c);
    ajl::RssReading m;
    m.header.frame_id = "map";
    m.position.x = r.x;
    m.position.y = r.y;
    m.position.z = 1.5;
    m.rss_dbm = r.rss_dbm;
    m.variance = 2.5;
    readings.push_back(m);
  }
  const std::uint32_t before_kill = 30, total = 50, min_readings = 3;
  auto publish = [&](std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k)
    {
      readings[k].header.stamp = ros::Time::now();
      pub.publish(readings[k]);
    }
  };
  publish(0, before_kill);
  // Kill as soon as the victims logged every reading, while their worker may still be updating (queued > 0).
  for (const auto& v : victims)
    ASSERT_TRUE(waitUntil(
        [&] {
          const auto s = v.first->status.get();
          return s && s->accepted == before_kill && s->logged == before_kill;
        },
        60.0))
        << v.first->node << " did not accept and log the first " << before_kill << " readings";

  std::vector<ajl::MapperStatus> before;
  std::vector<int> old_pids;
  std::vector<long> statuses_seen;
  for (const auto& v : victims)
  {
    before.push_back(*v.first->status.get());
    old_pids.push_back(pidOf(v.first->node));
    ASSERT_GT(old_pids.back(), 0) << "no pid of " << v.first->node;
    statuses_seen.push_back(v.first->status.count());
  }
  for (std::size_t k = 0; k < victims.size(); ++k)
    ASSERT_EQ(kill(old_pids[k], SIGKILL), 0) << victims[k].first->node;
  ros::WallDuration(0.3).sleep();
  // A power cut mid-write: the logs end in half a line (respawn_delay 2 s: the nodes are not back yet).
  for (const auto& v : victims)
  {
    std::ofstream out(v.second, std::ios::app);
    out << "R,1797000000.5,12.5,3";
  }

  for (std::size_t k = 0; k < victims.size(); ++k)
  {
    Localizer& l = *victims[k].first;
    ASSERT_TRUE(waitUntil(
        [&] {
          const int pid = pidOf(l.node);
          return pid > 0 && pid != old_pids[k] && l.status.count() > statuses_seen[k] &&
                 caughtUp(l, before_kill, before_kill - min_readings + 1) && connectedToUs(l.node, pub.getTopic());
        },
        60.0))
        << l.node << " was not respawned with its readings (status: accepted "
        << (l.status.get() ? l.status.get()->accepted : 0) << ")";
    const ajl::MapperStatus after = *l.status.get();
    EXPECT_EQ(after.accepted, before[k].accepted) << l.node << ": accepted readings lost";
    EXPECT_EQ(after.logged, before[k].logged) << l.node;
    std::printf("%s: killed with %u accepted, %u in the model, %u queued; respawned with %u accepted, all in the model\n",
                l.node.c_str(), before[k].accepted, before[k].readings, before[k].queued, after.accepted);
    const std::string log = readFile(victims[k].second);
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.back(), '\n') << victims[k].second << ": the incomplete line was not cut";
    EXPECT_EQ(log.find("R,1797000000.5,12.5,3"), std::string::npos) << victims[k].second;
  }

  for (const Localizer* l : {&mapper_ref, &single_ref})
    ASSERT_TRUE(waitUntil([&] { return caughtUp(*l, before_kill, before_kill - min_readings + 1); }, 60.0))
        << l->node << " did not take the first " << before_kill << " readings";
  publish(before_kill, total);
  const std::uint32_t updates = total - min_readings + 1;
  for (const Localizer* l : all)
    ASSERT_TRUE(waitUntil([&] { return caughtUp(*l, total, updates); }, 60.0))
        << l->node << " did not take all " << total << " readings";

  const std::vector<std::pair<Localizer*, Localizer*>> pairs = {{&mapper, &mapper_ref}, {&single, &single_ref}};
  for (const auto& p : pairs)
  {
    SCOPED_TRACE(p.first->node + " vs " + p.second->node);
    ajl::NextWaypoints::Response resumed, uninterrupted;
    ASSERT_TRUE(waypointsOfUpdate(p.first->planner, updates, resumed));
    ASSERT_TRUE(waypointsOfUpdate(p.second->planner, updates, uninterrupted));
    expectSamePoses(uninterrupted.waypoints, resumed.waypoints, "next waypoints");
    expectSamePoses(uninterrupted.plan, resumed.plan, "plan");
    ASSERT_TRUE(waitUntil(
        [&] {
          const auto a = p.first->estimates.get(), b = p.second->estimates.get();
          return a && b && a->update == updates && b->update == updates;
        },
        30.0));
    const auto a = p.first->estimates.get(), b = p.second->estimates.get();
    EXPECT_EQ(a->readings, b->readings);
    EXPECT_EQ(a->sme_valid, b->sme_valid);
    EXPECT_DOUBLE_EQ(a->sme.x, b->sme.x);
    EXPECT_DOUBLE_EQ(a->sme.y, b->sme.y);
    EXPECT_DOUBLE_EQ(a->boe.x, b->boe.x);
    EXPECT_DOUBLE_EQ(a->boe.y, b->boe.y);
    EXPECT_DOUBLE_EQ(a->boe_rss_dbm, b->boe_rss_dbm);
    if (std::isfinite(b->region_radius_m))
    {
      EXPECT_DOUBLE_EQ(a->region_radius_m, b->region_radius_m);
    }
  }
  for (const auto& v : victims)
    std::remove(v.second.c_str());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_kill_resume");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
