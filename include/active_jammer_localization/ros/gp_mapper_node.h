// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H

#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/MapperStatus.h>
#include <active_jammer_localization/RssReading.h>
#include <active_jammer_localization/Save.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/localization/team_acquisition.h"
#include "active_jammer_localization/ros/duplicate_reading_filter.h"
#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/ros/reading_log.h"
#include "active_jammer_localization/ros/timing_window.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief The GP node: a thin ROS wrapper that holds a localization::JammerLocalizer (composition, like
 *        robot_localization's RosFilter).
 *
 * Subscribes `readings` (RssReading; positions in another frame are transformed into the map frame with tf2).
 * The reading callback only checks a reading (frame/tf2, finite, on the map: rejected ones get a throttled warning
 * and a counter in `~status`), appends it to the append-only reading log and queues it; it never waits for the model.
 * A worker thread takes every reading queued since its last update (`batching: queued`, or min_batch of them with
 * `batching: fixed`) and runs addReading() + update() + acquire() on the localizer, then builds the output messages.
 * They are published on a ROS thread (a callback on the node's callback queue): `~mean`, `~stddev`, `~acquisition`
 * (nav_msgs/OccupancyGrid 0..100, scale on `~<layer>_scale`), `~acquisition_raw` (FloatGrid, full precision, for
 * aucb_planner), `~estimate` (PointStamped, SME), `~estimate_boe`, `~estimate_theta`, `~estimates` (JammerEstimate,
 * with the jammer list), `~jammers` (PoseArray of the jammers' BOE), `~markers` (MarkerArray); `~status` (MapperStatus) and `/diagnostics` report the counters and update times.
 * Services `~reset` (std_srvs/Trigger), `~save` (Save), `~load` (Save: reset, then replay a save/log file) wait for a
 * running update. All parameters come from the private handle; config/gp_mapper.yaml documents them.
 */
class GpMapperNode
{
public:
  /** @brief Receives every new acquisition grid (the single-process link to aucb_planner, no serialisation); called
   *         on a ROS callback thread, never on the worker. */
  using AcquisitionCallback = std::function<void(const FloatGridConstPtr&)>;

  /**
   * @param[in] nh public handle (topic `readings`; its callback queue runs the publishing)
   * @param[in] pnh private handle (parameters, outputs, services)
   * @param[in] tf shared tf2 buffer (single-process executable); null = own buffer and listener
   */
  GpMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf = nullptr);
  /** @brief Stops the worker (after its running update) and drops unpublished outputs. */
  ~GpMapperNode();
  GpMapperNode(const GpMapperNode&) = delete;
  GpMapperNode& operator=(const GpMapperNode&) = delete;

  /** @brief Read parameters, load the scenario, resume from a file when asked, advertise, subscribe, start the
   *         worker. @return false (logged) on any error */
  bool initialize();

  void setAcquisitionCallback(AcquisitionCallback callback) { acquisition_callback_ = std::move(callback); }

  /** @brief Convert, check, log and queue one reading (the worker is woken; no model work here). */
  void readingCallback(const RssReadingConstPtr& msg);

  /** @brief A consistent copy of the counters (what `~status` publishes). */
  MapperStatus status() const;
  const world::WorldModel& world() const { return world_; }

private:
  /** @brief An accepted reading waiting for the worker. */
  struct Queued
  {
    world::Reading reading;
    ros::Time stamp;                              // the reading's stamp (receipt time when it had none)
    std::chrono::steady_clock::time_point since;  // when it was queued (max_wait)
  };
  /** @brief The messages of one update, built by the worker, published on a ROS thread. */
  struct Outputs;

  bool loadParams();
  /** @brief Reading position in the map frame. @return false (why set) when no transform is available */
  bool toMapFrame(const RssReading& msg, double& x, double& y, std::string& why) const;
  /** @brief Why a reading's stamp is refused (max_reading_age / max_reading_future); empty = accepted. */
  std::string stampProblem(const ros::Time& stamp, const ros::Time& now) const;
  /** @brief Remember an accepted reading: events (save), the reading log. Requires queue_mutex_. @return logged */
  bool recordReading(const world::Reading& reading, bool log);
  /** @brief addReading() of a batch into the model (readings_, best_rss_). Requires model_mutex_. */
  void addToModel(const std::vector<Queued>& batch);
  /** @brief update() + acquire() of the localizer; returns false when nothing was pending. Requires model_mutex_.
   *  @throw what the localizer throws */
  bool ingest();
  /** @brief Team: every robot's pose (tf2), map and target (localization::acquireTeam()). Requires model_mutex_. */
  void acquireForTeam();
  /** @brief The pose of robot_frame in the map frame as a cell; nullopt (logged at debug level) without one. */
  std::optional<world::Cell> robotCell(const std::string& robot_frame) const;
  /** @brief ingest() with timing and counters; never throws (a failure is logged and counted). Requires
   *         model_mutex_. @return whether the model changed */
  bool timedIngest();
  /** @brief The output messages of the current model. Requires model_mutex_. */
  std::shared_ptr<Outputs> buildOutputs() const;
  /** @brief Publish outputs (a ROS thread). */
  void publishOutputs(const Outputs& out);
  /** @brief Hand outputs (null: status only) to the node's callback queue (called by the worker); at most one
   *         publishing callback waits, with the newest outputs. */
  void postOutputs(std::shared_ptr<Outputs> out);
  /** @brief Copy the localizer's counters into the status. Requires model_mutex_ and queue_mutex_. */
  void syncModelCounters();
  void publishStatus();
  /** @brief How many queued readings the next update takes now (0 = none is due); next_check = when to look again.
   *  Requires queue_mutex_. */
  std::size_t batchDue(std::chrono::steady_clock::time_point now, std::chrono::steady_clock::time_point& next_check) const;
  void workerLoop();
  /** @brief A fresh localizer (same parameters and seed): clears the model, the queue and the counters. Requires
   *         model_mutex_ and queue_mutex_. */
  void resetModel();
  /** @brief Replay the events of a log or save file (after its last reset); readings after its last update mark are
   *         queued for the worker. Requires model_mutex_ and queue_mutex_. @throw std::runtime_error */
  void replay(const std::string& path, bool log_events);
  std::map<std::string, std::string> stateOf() const;
  void statusTimerCallback(const ros::TimerEvent&);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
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
  std::vector<std::string> robots_;     // team: robot names (pose <name>/<robot_frame_>); empty = one robot
  bool coordinated_ = true;             // team coordination
  double tf_timeout_s_ = 0.0;
  int min_batch_ = 0;
  int min_readings_ = 0;
  double max_wait_s_ = 0.0;
  bool fixed_batches_ = false;          // batching: fixed
  int reading_queue_size_ = 0;
  double max_reading_age_s_ = 0.0;      // .inf = no check
  double max_reading_future_s_ = 0.0;   // .inf = no check
  int duplicate_window_ = 0;            // 0 = no check
  int timing_window_ = 0;              // kept in update_ms_
  int diag_queue_warn_ = 0;
  double diag_update_warn_s_ = 0.0;
  int diag_fit_failures_error_ = 0;
  bool log_readings_ = false;
  std::string reading_log_path_;
  std::string resume_from_;             // empty: start empty
  std::string save_path_;
  double display_z_ = 0.0;
  EstimateMarkerParams marker_params_;
  localization::LocalizerParams params_;
  world::WorldParams world_params_;

  world::WorldModel world_;

  // Lock order: model_mutex_ before queue_mutex_. The reading callback takes queue_mutex_ only (briefly), so it never
  // waits for an update; the worker holds model_mutex_ during an update, the services hold both.
  mutable std::mutex model_mutex_;
  // --- guarded by model_mutex_ ---
  std::unique_ptr<localization::JammerLocalizer> localizer_;
  std::vector<world::Reading> readings_;  // readings in the model, map frame (markers)
  ros::Time newest_stamp_;                // newest reading stamp in the model
  double best_rss_ = -std::numeric_limits<double>::infinity();
  localization::AcquireResult last_acquire_;
  std::vector<localization::TeamTarget> team_;  // team: each robot's map and target of the last update
  long in_model_since_update_ = 0;        // readings added to the model since the last successful update

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  // --- guarded by queue_mutex_ ---
  std::deque<Queued> queue_;
  std::size_t in_update_ = 0;             // readings the running update took from queue_, not yet counted in the model
  std::vector<LogEvent> events_;          // since the last reset: what save writes (reading and update marks)
  ReadingLog log_;
  DuplicateReadingFilter duplicates_;     // the accepted readings since the last reset (duplicate_window of them)
  MapperStatus status_;                   // counters; the model's are copied in after each update
  TimingWindow update_ms_;                // the last timing_window update times [ms]
  int fit_failure_streak_ = 0;            // consecutive refits that failed
  bool last_update_threw_ = false;
  std::string last_error_;
  bool stop_ = false;
  std::vector<std::optional<world::Cell>> goals_;  // team: the target each robot's planner last reported
  std::shared_ptr<Outputs> unpublished_;  // the newest outputs no ROS thread published yet
  bool publish_posted_ = false;           // a publishing callback is on the callback queue

  std::thread worker_;
  AcquisitionCallback acquisition_callback_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;

  ros::Subscriber reading_sub_;
  ros::Publisher mean_pub_, stddev_pub_, acquisition_pub_;
  ros::Publisher mean_scale_pub_, stddev_scale_pub_, acquisition_scale_pub_;
  ros::Publisher acquisition_raw_pub_, estimate_pub_, estimate_boe_pub_, estimate_theta_pub_, estimates_pub_, jammers_pub_;
  ros::Publisher markers_pub_, status_pub_;
  std::vector<ros::Publisher> robot_raw_pubs_;   // team: <robot>/acquisition_raw
  std::vector<ros::Subscriber> robot_goal_subs_; // team: <robot>/target
  ros::ServiceServer reset_srv_, save_srv_, load_srv_;
  ros::Timer status_timer_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_GP_MAPPER_NODE_H
