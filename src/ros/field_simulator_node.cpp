// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/field_simulator_node.h"

#include "active_jammer_localization/ros/param_reader.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/exceptions.h>

#include <exception>
#include <memory>
#include <stdexcept>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"

namespace active_jammer_localization
{
RssReading toRssReadingMsg(const world::Reading& reading, const std::string& frame_id, const ros::Time& stamp,
                           double receiver_z)
{
  RssReading msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.position.x = reading.x;
  msg.position.y = reading.y;
  msg.position.z = receiver_z;
  msg.rss_dbm = reading.rss_dbm;
  msg.variance = reading.variance;
  return msg;
}

FieldSimulatorNode::FieldSimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

bool FieldSimulatorNode::loadParams()
{
  const ParamReader r(pnh_, kFieldSimulator);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    map_frame_ = r.getOptional<std::string>("map_frame").value_or("");
    base_frame_ = r.get<std::string>("base_frame");
    rate_hz_ = r.get<double>("rate");
    seed_ = r.get<int>("seed");
    noise_variance_ = r.getOptional<double>("noise_variance");
    field_source_ = r.get<std::string>("field_source");
    builtin_.path_loss_exponent = r.get<double>("builtin_path_loss_exponent");
    builtin_.wall_loss_db = r.get<double>("builtin_wall_loss_db");
    builtin_.max_walls = r.get<int>("builtin_max_walls");
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  return true;
}

bool FieldSimulatorNode::initialize()
{
  if (!loadParams())
    return false;
  field::FieldMapConstPtr f;
  std::string how;
  try
  {
    world::WorldParams wp;
    const world::Scenario s = world::loadScenario(scenario_);
    field::GroundTruth truth = field::GroundTruth::read(s.file);  // a simulator may see the truth
    const bool use_file = field_source_ == "file" || (field_source_ == "auto" && !truth.fieldPath().empty());
    wp.build_octree = !use_file;  // the built-in model needs the OctoMap; a field file does not
    world_ = world::WorldModel::fromScenario(s, wp);
    for (const auto& w : truth.warnings())
      ROS_WARN_STREAM("field_simulator: " << w);
    if (use_file)
    {
      truth = field::GroundTruth::load(world_);
      f = truth.field();
      how = "field " + truth.fieldPath();
    }
    else
    {
      field::PropagationParams p = field::PropagationParams::fromScenario(s, truth.firstJammer());
      p.path_loss_exponent = builtin_.path_loss_exponent;
      p.wall_loss_db = builtin_.wall_loss_db;
      p.max_walls = builtin_.max_walls;
      f = std::make_shared<field::FieldMap>(field::PropagationModel::makeField(world_, p));
      how = "built-in model (gamma " + std::to_string(p.path_loss_exponent) + ", wall loss " +
            std::to_string(p.wall_loss_db) + " dB)";
    }
    field::MeasurementParams mp = field::MeasurementParams::fromScenario(s.measurement);
    if (noise_variance_)
      mp.noise_variance = *noise_variance_;
    sim_ = std::make_unique<field::MeasurementSimulator>(f, mp, static_cast<std::uint32_t>(seed_));
    receiver_z_ = world_.groundZ() + s.measurement.receiver_height;
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("field_simulator: cannot load scenario '" << scenario_ << "': " << e.what());
    return false;
  }
  for (const auto& w : world_.warnings())
    ROS_WARN_STREAM("field_simulator: " << w);
  if (map_frame_.empty())
    map_frame_ = world_.scenario().frame_id;

  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  pub_ = nh_.advertise<RssReading>("rss", 10);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate_hz_), &FieldSimulatorNode::onTimer, this);
  ROS_INFO_STREAM("field_simulator: '" << world_.scenario().name << "' from " << how << ", noise variance "
                                       << sim_->params().noise_variance << " dB^2, floor "
                                       << (sim_->params().floor_dbm ? std::to_string(*sim_->params().floor_dbm)
                                                                     : std::string("none"))
                                       << ", " << rate_hz_ << " Hz, pose " << map_frame_ << " -> " << base_frame_
                                       << ", seed " << seed_);
  return true;
}

bool FieldSimulatorNode::publishOnce()
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_buffer_.lookupTransform(map_frame_, base_frame_, ros::Time(0));
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_STREAM_THROTTLE(5.0, "field_simulator: no pose " << map_frame_ << " -> " << base_frame_ << ": "
                                                              << e.what());
    return false;
  }
  const double x = t.transform.translation.x, y = t.transform.translation.y;
  world::Reading r;
  try
  {
    r = sim_->readAt(x, y);
  }
  catch (const std::out_of_range& e)
  {
    ROS_WARN_STREAM_THROTTLE(5.0, "field_simulator: robot at (" << x << ", " << y << ") is off the map, no reading");
    return false;
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_STREAM_THROTTLE(5.0, "field_simulator: robot at (" << x << ", " << y
                                                                << ") is inside a building, no reading");
    return false;
  }
  const ros::Time stamp = t.header.stamp.isZero() ? ros::Time::now() : t.header.stamp;
  pub_.publish(toRssReadingMsg(r, map_frame_, stamp, receiver_z_));
  if (published_++ == 0)
    ROS_INFO_STREAM("field_simulator: first reading " << r.rss_dbm << " dBm at (" << x << ", " << y << ")");
  return true;
}

void FieldSimulatorNode::onTimer(const ros::TimerEvent&)
{
  publishOnce();
}

}  // namespace active_jammer_localization
