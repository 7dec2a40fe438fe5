// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H

#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/RssReading.h>
#include <active_jammer_localization/Save.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/ros/reading_log.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief The GP node: a thin ROS wrapper that holds a localization::JammerLocalizer (composition, like
 *        robot_localization's RosFilter).
 *
 * Subscribes `readings` (RssReading; positions in another frame are transformed into the map frame with tf2),
 * rejects NaN/off-map/untransformable readings with a throttled warning (counted in `~status`), appends every
 * accepted reading to an append-only log, and after every batch of readings updates the model and publishes:
 * `~mean`, `~stddev`, `~acquisition` (nav_msgs/OccupancyGrid 0..100, scale on `~<layer>_scale`),
 * `~acquisition_raw` (FloatGrid, full precision, for aucb_planner), `~estimate` (PointStamped, SME),
 * `~estimate_boe`, `~estimate_theta`, `~estimates` (JammerEstimate), `~markers` (MarkerArray), `~status`.
 * Services `~reset` (std_srvs/Trigger), `~save` (Save), `~load` (Save: reset, then replay a save/log file).
 * All parameters come from the private handle; config/gp_mapper.yaml documents them.
 */
class GpMapperNode
{
public:
  /** @brief Receives every new acquisition grid (the single-process link to aucb_planner, no serialisation). */
  using AcquisitionCallback = std::function<void(const FloatGridConstPtr&)>;

  /**
   * @param[in] nh public handle (topic `readings`)
   * @param[in] pnh private handle (parameters, outputs, services)
   * @param[in] tf shared tf2 buffer (single-process executable); null = own buffer and listener
   */
  GpMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf = nullptr);

  /** @brief Read parameters, load the scenario, resume from a file when asked, advertise, subscribe.
   *  @return false (logged) on any error */
  bool initialize();

  void setAcquisitionCallback(AcquisitionCallback callback) { acquisition_callback_ = std::move(callback); }

  /** @brief Convert, check, log and queue one reading; updates the model when a batch is complete. */
  void readingCallback(const RssReadingConstPtr& msg);

  const MapperStatus& status() const { return status_; }
  const world::WorldModel& world() const { return world_; }

private:
  bool loadParams();
  /** @brief Reading position in the map frame. @return false (why set) when no transform is available */
  bool toMapFrame(const RssReading& msg, double& x, double& y, std::string& why) const;
  /** @brief Queue an accepted reading (and log it when log = true). */
  void queue(const world::Reading& reading, bool log);
  /** @brief update() + acquire() of the localizer; returns false when nothing was queued. */
  bool ingest();
  /** @brief ingest(), log the update mark, publish everything. */
  void updateAndPublish();
  void publishOutputs();
  void publishStatus();
  /** @brief A fresh localizer (same parameters and seed): clears the model. */
  void resetModel();
  /** @brief Replay the events of a log or save file (after its last reset). @throw std::runtime_error */
  void replay(const std::string& path, bool log_events);
  std::map<std::string, std::string> stateOf() const;
  void flushTimerCallback(const ros::TimerEvent&);
  void statusTimerCallback(const ros::TimerEvent&);
  bool resetService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool saveService(Save::Request& req, Save::Response& res);
  bool loadService(Save::Request& req, Save::Response& res);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::shared_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  // Parameters (parameter_table.cpp; config/gp_mapper.yaml).
  std::string scenario_;
  std::string frame_id_;
  std::string robot_frame_;             // robot pose for the local exploitation step (tf2, optional)
  double tf_timeout_s_ = 0.0;
  int min_batch_ = 0;
  int min_readings_ = 0;
  double max_wait_s_ = 0.0;
  bool log_readings_ = false;
  std::string reading_log_path_;
  std::string resume_from_;             // empty: start empty
  std::string save_path_;
  double display_z_ = 0.0;
  EstimateMarkerParams marker_params_;
  localization::LocalizerParams params_;
  world::WorldParams world_params_;

  world::WorldModel world_;
  std::unique_ptr<localization::JammerLocalizer> localizer_;
  ReadingLog log_;
  std::vector<LogEvent> events_;        // since the last reset: what save writes
  std::vector<world::Reading> readings_;  // accepted readings, map frame
  int pending_ = 0;
  ros::Time pending_since_;
  ros::Time newest_stamp_;              // newest reading stamp of the pending batch
  double best_rss_ = -std::numeric_limits<double>::infinity();
  localization::AcquireResult last_acquire_;
  AcquisitionCallback acquisition_callback_;
  MapperStatus status_;

  ros::Subscriber reading_sub_;
  ros::Publisher mean_pub_, stddev_pub_, acquisition_pub_;
  ros::Publisher mean_scale_pub_, stddev_scale_pub_, acquisition_scale_pub_;
  ros::Publisher acquisition_raw_pub_, estimate_pub_, estimate_boe_pub_, estimate_theta_pub_, estimates_pub_;
  ros::Publisher markers_pub_, status_pub_;
  ros::ServiceServer reset_srv_, save_srv_, load_srv_;
  ros::Timer flush_timer_, status_timer_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H
