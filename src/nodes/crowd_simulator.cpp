// SPDX-License-Identifier: BSD-3-Clause
// Simulation only: the paper's D0, `count` (b0 = 35) "crowdsourced" readings at distinct cells drawn uniformly from
// F, read from the scenario's field with seeded noise, published once on `readings` (RssReading, map frame) as soon
// as a subscriber is there. On a real deployment, crowdsourced readings come from elsewhere (phones, earlier runs:
// gp_mapper's ~load of a reading log).
#include <active_jammer_localization/RssReading.h>
#include <ros/ros.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/ros/field_simulator_node.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/world/world_model.h"

namespace ajl = active_jammer_localization;

int main(int argc, char** argv)
{
  ros::init(argc, argv, "crowd_simulator");
  ros::NodeHandle nh, pnh("~");
  const ajl::ParamReader params(pnh, ajl::kCrowdSimulator);
  try
  {
    const std::string scenario = params.get<std::string>("scenario");
    const int count = params.get<int>("count");
    const int seed = params.get<int>("seed");
    const double wait_s = params.get<double>("wait");
    params.warnUnknownKeys();
    ajl::world::WorldParams wp;
    wp.build_octree = false;
    const auto world = ajl::world::WorldModel::load(scenario, wp);
    const ajl::field::FieldMapConstPtr field = ajl::field::GroundTruth::load(world).field();
    ajl::field::MeasurementSimulator sim(
        field, ajl::field::MeasurementParams::fromScenario(world.scenario().measurement),
        static_cast<std::uint64_t>(seed) * 7919u + 1u);
    ros::Publisher pub = nh.advertise<ajl::RssReading>("readings", std::max(1, count));
    const ros::WallTime t0 = ros::WallTime::now();
    while (ros::ok() && pub.getNumSubscribers() == 0 && (ros::WallTime::now() - t0).toSec() < wait_s)
      ros::WallDuration(0.1).sleep();
    if (pub.getNumSubscribers() == 0)
    {
      ROS_ERROR_STREAM("crowd_simulator: nobody subscribed " << pub.getTopic() << " within " << wait_s << " s");
      return 1;
    }
    ros::WallDuration(0.5).sleep();  // let the subscriber's connection settle
    const auto& F = world.feasibleSet();
    std::vector<int> cells(F.size());
    std::iota(cells.begin(), cells.end(), 0);
    std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
    std::shuffle(cells.begin(), cells.end(), rng);
    const int n = std::min<int>(count, static_cast<int>(cells.size()));
    for (int k = 0; k < n; ++k)
    {
      const auto r = sim.readCell(F.cell(static_cast<std::size_t>(cells[static_cast<std::size_t>(k)])));
      pub.publish(ajl::toRssReadingMsg(r, world.scenario().frame_id.empty() ? "map" : world.scenario().frame_id,
                                       ros::Time::now(), world.scenario().measurement.receiver_height));
    }
    ROS_INFO_STREAM("crowd_simulator: published " << n << " crowdsourced readings (D0) on " << pub.getTopic());
    ros::WallDuration(2.0).sleep();  // keep the connection until the queue is flushed
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("crowd_simulator: " << e.what());
    return 1;
  }
  return 0;
}
