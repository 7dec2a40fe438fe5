// SPDX-License-Identifier: BSD-3-Clause
// Measures the latency from a reading to new waypoints: publishes one reading of the scenario's field at a random
// cell of F, waits for the planner's next `waypoints` message, repeats. Run it against gp_mapper (min_batch 1) and
// aucb_planner (replan every_map) or the single-process jammer_localizer; see docs/ROS.md "Latency".
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/RssReading.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <random>
#include <vector>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/ros/field_simulator_node.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/world/world_model.h"

namespace ajl = active_jammer_localization;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv)
{
  ros::init(argc, argv, "latency_probe");
  ros::NodeHandle nh, pnh("~");
  std::string scenario, waypoints_topic, status_topic;
  int count = 0, warmup = 0, seed = 0;
  const ajl::ParamReader params(pnh, ajl::kLatencyProbe);
  try
  {
    scenario = params.get<std::string>("scenario");
    waypoints_topic = params.get<std::string>("waypoints_topic");
    status_topic = params.get<std::string>("status_topic");
    count = params.get<int>("count");
    warmup = params.get<int>("warmup");
    seed = params.get<int>("seed");
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("latency_probe: " << e.what());
    return 1;
  }
  params.warnUnknownKeys();

  const auto world = ajl::world::WorldModel::load(scenario);
  const ajl::field::FieldMapConstPtr field = ajl::field::GroundTruth::load(world).field();
  ajl::field::MeasurementSimulator sim(field, ajl::field::MeasurementParams::fromScenario(world.scenario().measurement),
                                       static_cast<std::uint64_t>(seed));

  std::mutex mutex;
  std::condition_variable cv;
  long received = 0;
  Clock::time_point last_receipt;
  double last_update_ms = 0.0;
  ros::Subscriber wp_sub = nh.subscribe<nav_msgs::Path>(waypoints_topic, 10, [&](const nav_msgs::Path::ConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex);
    last_receipt = Clock::now();
    ++received;
    cv.notify_all();
  });
  ros::Subscriber st_sub = nh.subscribe<ajl::MapperStatus>(status_topic, 10, [&](const ajl::MapperStatus::ConstPtr& s) {
    std::lock_guard<std::mutex> lock(mutex);
    last_update_ms = s->last_update_ms;
  });
  ros::Publisher pub = nh.advertise<ajl::RssReading>("readings", 100);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const ros::WallTime t0 = ros::WallTime::now();
  while (ros::ok() && (pub.getNumSubscribers() == 0 || wp_sub.getNumPublishers() == 0) &&
         (ros::WallTime::now() - t0).toSec() < 30.0)
    ros::WallDuration(0.05).sleep();
  if (pub.getNumSubscribers() == 0)
  {
    ROS_FATAL("latency_probe: nobody subscribes %s", pub.getTopic().c_str());
    return 1;
  }

  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  const auto& F = world.feasibleSet();
  std::uniform_int_distribution<int> pick(0, static_cast<int>(F.size()) - 1);
  std::vector<double> latency_ms, update_ms;
  for (int k = 0; k < warmup + count && ros::ok(); ++k)
  {
    const auto r = sim.readCell(F.cell(static_cast<std::size_t>(pick(rng))));
    const ajl::RssReading m = ajl::toRssReadingMsg(r, "map", ros::Time::now(), 0.0);
    std::unique_lock<std::mutex> lock(mutex);
    const long before = received;
    const Clock::time_point sent = Clock::now();
    pub.publish(m);
    const bool got = cv.wait_for(lock, std::chrono::seconds(20), [&] { return received > before; });
    if (!got)
    {
      if (k >= 2)  // the first readings (below gp_mapper's min_readings) produce no map
        ROS_WARN("latency_probe: no waypoints within 20 s after reading %d", k);
      continue;
    }
    const double ms = std::chrono::duration<double, std::milli>(last_receipt - sent).count();
    lock.unlock();
    ros::WallDuration(0.05).sleep();  // let the status of this update arrive
    lock.lock();
    if (k >= warmup)
    {
      latency_ms.push_back(ms);
      update_ms.push_back(last_update_ms);
    }
  }
  if (latency_ms.empty())
  {
    ROS_FATAL("latency_probe: no measurement");
    return 1;
  }
  auto q = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
  };
  std::printf("latency_probe: %zu readings after %d warm-up readings, |F| = %zu\n", latency_ms.size(), warmup,
              F.size());
  std::printf("  reading -> waypoints [ms]: median %.1f  p10 %.1f  p90 %.1f  max %.1f\n", q(latency_ms, 0.5),
              q(latency_ms, 0.1), q(latency_ms, 0.9), q(latency_ms, 1.0));
  std::printf("  gp_mapper update (GP + posterior + acquisition + messages) [ms]: median %.1f  p90 %.1f  max %.1f\n",
              q(update_ms, 0.5), q(update_ms, 0.9), q(update_ms, 1.0));
  std::fflush(stdout);
  return 0;
}
