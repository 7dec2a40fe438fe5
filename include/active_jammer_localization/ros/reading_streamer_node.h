// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_READING_STREAMER_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_READING_STREAMER_NODE_H

#include <active_jammer_localization/MapperStatus.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/field/measurement_simulator.h"
#include "active_jammer_localization/planning/sampling_strategy.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief The soak harness: streams readings of the scenario's field (field::MeasurementSimulator, as
 *        field_simulator) at `rate` Hz for `duration` s along a random 4-neighbour walk over F (planning's RM
 *        strategy, driven at `speed` m/s), then compares what it sent with gp_mapper's `~status`.
 *
 * With `use_tf`, every reading is published in `base_frame` at its origin and the robot pose (plus Gaussian
 * `tf_jitter`) is broadcast on tf2 at the reading's stamp, so gp_mapper transforms every reading; otherwise
 * readings are in the map frame. At the end it latches `~sent` (std_msgs/UInt32), waits until the mapper's queue
 * is empty (at most `quiet_timeout` s) and prints sent / received / accepted / logged / in model, the update times
 * it saw (p50 / p95 / max) and the mapper's memory (rss_kb) after every minute. Private parameters: the
 * reading_streamer table in docs/ROS.md.
 */
class ReadingStreamerNode
{
public:
  /** @param[in] nh public handle (`readings`, the status topic) @param[in] pnh private handle */
  ReadingStreamerNode(ros::NodeHandle nh, ros::NodeHandle pnh);

  /** @brief Read parameters, load the scenario and field, advertise, subscribe. @return false (logged) on error */
  bool initialize();

  /** @brief Stream, wait for the mapper, print the report (needs a spinner for the status).
   *  @return 0 when no reading was dropped and every accepted reading is logged and in the model, else 1 */
  int run();

private:
  bool loadParams();
  /** @brief Advance the robot by one reading period along the walk; returns the map-frame position [m]. */
  void advance(double& x, double& y);
  void statusCallback(const MapperStatus::ConstPtr& msg);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string scenario_;
  std::string base_frame_;
  std::string status_topic_;
  double rate_hz_ = 0.0;
  double duration_s_ = 0.0;
  double speed_ = 0.0;
  bool use_tf_ = true;
  double tf_jitter_m_ = 0.0;
  double quiet_timeout_s_ = 0.0;
  int seed_ = 0;

  world::WorldModel world_;
  std::unique_ptr<field::MeasurementSimulator> sim_;
  planning::SamplingStrategyPtr walk_;
  std::mt19937 rng_;
  double receiver_z_ = 1.5;
  int agent_ = 0;                  // F index of the cell the robot drives from
  std::vector<int> ahead_;         // F indices still to drive to
  double progress_m_ = 0.0;        // distance driven from agent_ towards ahead_.front()

  ros::Publisher reading_pub_, sent_pub_;
  ros::Subscriber status_sub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;

  std::mutex mutex_;
  MapperStatus::ConstPtr status_;              // the latest
  std::map<std::uint32_t, double> update_ms_;  // update number -> its time [ms], as seen in the status
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_READING_STREAMER_NODE_H
