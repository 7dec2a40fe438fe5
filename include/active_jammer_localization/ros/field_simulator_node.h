// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_FIELD_SIMULATOR_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_FIELD_SIMULATOR_NODE_H

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "active_jammer_localization/RssReading.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/field/propagation_model.h"
#include "active_jammer_localization/world/reading.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/** @brief Convert a core reading to the ROS message (position z = receiver height above ground_z). */
RssReading toRssReadingMsg(const world::Reading& reading, const std::string& frame_id, const ros::Time& stamp,
                           double receiver_z);

/**
 * @brief Thin ROS wrapper around field::MeasurementSimulator: at a fixed rate it looks up the robot pose
 *        (tf2, `map_frame` -> `base_frame`) and publishes a noisy reading of the scenario's field there on
 *        `rss` (active_jammer_localization/RssReading).
 *
 * The field is the scenario's ray-traced field.csv, or the built-in propagation model (log-distance + wall
 * loss through the OctoMap) when the scenario has none or `field_source` is `builtin`. Poses off the map or
 * inside a building give no reading (throttled warning), never a made-up value.
 * Private parameters: config/field_simulator.yaml.
 */
class FieldSimulatorNode
{
public:
  /** @param[in] nh public handle (`rss`) @param[in] pnh private handle (parameters) */
  FieldSimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read parameters, load scenario and field, advertise, start the timer. @return false (logged) on error */
  bool initialize();

  /** @brief One reading at the current tf2 pose; publishes it and returns true, or false when none was possible. */
  bool publishOnce();

private:
  bool loadParams();
  void onTimer(const ros::TimerEvent&);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Publisher pub_;
  ros::Timer timer_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::string scenario_;
  std::string map_frame_;                // empty until initialize(): then the scenario's frame when not set
  std::string base_frame_;
  std::string field_source_;
  double rate_hz_ = 0.0;
  std::optional<double> noise_variance_;  // absent: the scenario's value
  int seed_ = 0;
  field::PropagationParams builtin_;

  world::WorldModel world_;
  std::unique_ptr<field::MeasurementSimulator> sim_;
  double receiver_z_ = 1.5;
  std::uint64_t published_ = 0;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_FIELD_SIMULATOR_NODE_H
