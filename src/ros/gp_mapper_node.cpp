// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/gp_mapper_node.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PointStamped.h>
#include <ros/callback_queue.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "active_jammer_localization/gp/elapsed.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace
{
using Clock = std::chrono::steady_clock;

std::string defaultLogDir()
{
  if (const char* home = std::getenv("ROS_HOME"))
    return std::string(home) + "/active_jammer_localization";
  if (const char* home = std::getenv("HOME"))
    return std::string(home) + "/.ros/active_jammer_localization";
  return "/tmp/active_jammer_localization";
}

std::string nodeBaseName(const ros::NodeHandle& pnh)
{
  std::string ns = pnh.getNamespace();
  for (char& c : ns)
    if (c == '/')
      c = '_';
  while (!ns.empty() && ns.front() == '_')
    ns.erase(ns.begin());
  return ns.empty() ? "gp_mapper" : ns;
}

std::string joinVector(const Eigen::VectorXd& v)
{
  std::ostringstream ss;
  ss.precision(17);
  for (Eigen::Index k = 0; k < v.size(); ++k)
    ss << (k ? " " : "") << v[k];
  return ss.str();
}

/** The process's resident memory [kB] (VmRSS in /proc/self/status); 0 where there is no /proc. */
std::uint32_t residentKb()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return static_cast<std::uint32_t>(std::strtoul(line.c_str() + 6, nullptr, 10));
  return 0;
}

/** A callback on a ROS callback queue that runs a function (the worker hands its outputs to a ROS thread). */
class FunctionCallback : public ros::CallbackInterface
{
public:
  explicit FunctionCallback(std::function<void()> f) : f_(std::move(f)) {}
  CallResult call() override
  {
    f_();
    return Success;
  }

private:
  std::function<void()> f_;
};
}  // namespace

/** The messages of one update. */
struct GpMapperNode::Outputs
{
  FloatGridPtr raw;  // null when the acquisition map is not over F
  std::vector<FloatGridPtr> robot_raw;  // team: each robot's map and target (robots_ order)
  std::optional<std::pair<nav_msgs::OccupancyGrid, GridScale>> acquisition, mean, stddev;
  std::optional<geometry_msgs::PointStamped> sme, boe, theta;
  JammerEstimate estimates;
  geometry_msgs::PoseArray jammers;
  visualization_msgs::MarkerArray markers;
};

GpMapperNode::GpMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf)
  : nh_(nh), pnh_(pnh), tf_(std::move(tf))
{
  if (!tf_)
  {
    tf_ = std::make_shared<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_);
  }
}

GpMapperNode::~GpMapperNode()
{
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  queue_cv_.notify_all();
  if (worker_.joinable())
    worker_.join();
  // Outputs the worker posted but no ROS thread ran yet refer to this node: drop them.
  if (ros::CallbackQueueInterface* q = nh_.getCallbackQueue())
    if (auto* queue = dynamic_cast<ros::CallbackQueue*>(q))
      queue->removeByID(reinterpret_cast<std::uint64_t>(this));
}

bool GpMapperNode::loadParams()
{
  const ParamReader r(pnh_, kGpMapper);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    frame_id_ = r.getOptional<std::string>("frame_id").value_or("");
    robot_frame_ = r.get<std::string>("robot_frame");
    robots_.clear();
    if (const std::optional<std::string> names = r.getOptional<std::string>("robots"))
    {
      std::stringstream ss(*names);
      std::string name;
      while (std::getline(ss, name, ','))
      {
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.empty() || std::find(robots_.begin(), robots_.end(), name) != robots_.end())
          throw std::invalid_argument(r.fullName("robots") + ": empty or repeated robot name in '" + *names + "'");
        robots_.push_back(name);
      }
    }
    coordinated_ = r.get<std::string>("coordination") == "coordinated";
    tf_timeout_s_ = r.get<double>("tf_timeout");
    min_batch_ = r.get<int>("min_batch");
    min_readings_ = r.get<int>("min_readings");
    max_wait_s_ = r.get<double>("max_wait");
    fixed_batches_ = r.get<std::string>("batching") == "fixed";
    reading_queue_size_ = r.get<int>("reading_queue_size");
    max_reading_age_s_ = r.get<double>("max_reading_age");
    max_reading_future_s_ = r.get<double>("max_reading_future");
    duplicate_window_ = r.get<int>("duplicate_window");
    timing_window_ = r.get<int>("timing_window");
    diag_queue_warn_ = r.get<int>("diag_queue_warn");
    diag_update_warn_s_ = r.get<double>("diag_update_warn");
    diag_fit_failures_error_ = r.get<int>("diag_fit_failures_error");
    log_readings_ = r.get<bool>("log_readings");
    reading_log_path_ = r.getOptional<std::string>("reading_log")
                            .value_or(defaultLogDir() + "/" + nodeBaseName(pnh_) + "_readings.csv");
    resume_from_ = r.getOptional<std::string>("resume_from").value_or("");
    save_path_ = r.getOptional<std::string>("save_path").value_or(reading_log_path_ + ".save");
    display_z_ = r.get<double>("display_z");
    marker_params_.reading_size = r.get<double>("marker_reading_size");
    marker_params_.estimate_size = r.get<double>("marker_estimate_size");
    world_params_.obstacle_min_height_m = r.get<double>("obstacle_min_height");
    loadLocalizerParams(r, params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  update_ms_ = TimingWindow(static_cast<std::size_t>(timing_window_));
  world_params_.build_octree = false;  // the GP needs the grid and heights only
  // gp_mapper computes the acquisition map over F for aucb_planner, which holds the strategy.
  params_.strategy = "aucb";
  return true;
}

bool GpMapperNode::initialize()
{
  if (!loadParams())
    return false;
  try
  {
    world_ = world::WorldModel::load(scenario_, world_params_);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": cannot load scenario " << scenario_ << ": " << e.what());
    return false;
  }
  if (frame_id_.empty())
    frame_id_ = world_.scenario().frame_id.empty() ? "map" : world_.scenario().frame_id;
  for (const std::string& w : world_.warnings())
    ROS_WARN_STREAM(pnh_.getNamespace() << ": scenario: " << w);

  const bool latch = true;
  mean_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("mean", 1, latch);
  stddev_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("stddev", 1, latch);
  acquisition_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("acquisition", 1, latch);
  mean_scale_pub_ = pnh_.advertise<GridScale>("mean_scale", 1, latch);
  stddev_scale_pub_ = pnh_.advertise<GridScale>("stddev_scale", 1, latch);
  acquisition_scale_pub_ = pnh_.advertise<GridScale>("acquisition_scale", 1, latch);
  acquisition_raw_pub_ = pnh_.advertise<FloatGrid>("acquisition_raw", 1, latch);
  estimate_pub_ = pnh_.advertise<geometry_msgs::PointStamped>("estimate", 1, latch);
  estimate_boe_pub_ = pnh_.advertise<geometry_msgs::PointStamped>("estimate_boe", 1, latch);
  estimate_theta_pub_ = pnh_.advertise<geometry_msgs::PointStamped>("estimate_theta", 1, latch);
  estimates_pub_ = pnh_.advertise<JammerEstimate>("estimates", 1, latch);
  jammers_pub_ = pnh_.advertise<geometry_msgs::PoseArray>("jammers", 1, latch);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, latch);
  status_pub_ = pnh_.advertise<MapperStatus>("status", 10, latch);
  goals_.assign(robots_.size(), std::nullopt);
  for (std::size_t k = 0; k < robots_.size(); ++k)
  {
    // Each robot's own map and target for its aucb_planner, and the target that planner plans to (its goal).
    robot_raw_pubs_.push_back(nh_.advertise<FloatGrid>(robots_[k] + "/acquisition_raw", 1, latch));
    robot_goal_subs_.push_back(nh_.subscribe<geometry_msgs::PointStamped>(
        robots_[k] + "/target", 1, [this, k](const geometry_msgs::PointStamped::ConstPtr& msg) {
          if (!msg->header.frame_id.empty() && msg->header.frame_id != frame_id_)
          {
            ROS_WARN_STREAM_THROTTLE(10.0, pnh_.getNamespace() << ": " << robots_[k] << "/target in frame "
                                                               << msg->header.frame_id << ", not " << frame_id_
                                                               << ": ignored");
            return;
          }
          std::lock_guard<std::mutex> lock(queue_mutex_);
          goals_[k] = world_.geometry().cellAt(msg->point.x, msg->point.y);
        }));
  }

  std::shared_ptr<Outputs> resumed;
  try
  {
    std::lock_guard<std::mutex> model(model_mutex_);
    std::lock_guard<std::mutex> queue(queue_mutex_);
    resetModel();
    const bool same_file = !resume_from_.empty() && resume_from_ == reading_log_path_;
    std::error_code ec;
    if (same_file && !std::filesystem::exists(resume_from_, ec))
      // respawn="true" with resume_from = the node's own log: the first start has nothing to resume yet.
      ROS_INFO_STREAM(pnh_.getNamespace() << ": resume_from " << resume_from_
                                          << " (the reading log) does not exist yet: starting empty");
    else if (!resume_from_.empty())
      replay(resume_from_, false);
    if (log_readings_)
    {
      if (const std::size_t cut = log_.open(reading_log_path_); cut > 0)
        ROS_WARN_STREAM(pnh_.getNamespace() << ": reading log " << reading_log_path_ << ": cut an incomplete last line ("
                                            << cut << " bytes, written when the node died); the rest is kept");
      if (!same_file)
      {
        // A new session in an existing log starts with a reset mark; a resumed one repeats what it replayed.
        log_.append(LogEvent{LogEvent::Type::kReset, {}});
        for (const LogEvent& e : events_)
          log_.append(e);
      }
      status_.reading_log = reading_log_path_;
    }
    // Replayed readings count as received, accepted and (in this session's log) logged.
    status_.received = status_.accepted = static_cast<std::uint32_t>(readings_.size() + queue_.size());
    status_.logged = log_.isOpen() ? status_.accepted : 0;
    if (localizer_->updates() > 0)
      resumed = buildOutputs();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  if (resumed)
    publishOutputs(*resumed);

  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_, pnh_.getNamespace());
  diagnostics_->setHardwareID("none");  // a software node
  diagnostics_->add("readings and model", this, &GpMapperNode::diagnose);

  worker_ = std::thread(&GpMapperNode::workerLoop, this);
  reading_sub_ = nh_.subscribe("readings", static_cast<std::uint32_t>(reading_queue_size_),
                              &GpMapperNode::readingCallback, this);
  reset_srv_ = pnh_.advertiseService("reset", &GpMapperNode::resetService, this);
  save_srv_ = pnh_.advertiseService("save", &GpMapperNode::saveService, this);
  load_srv_ = pnh_.advertiseService("load", &GpMapperNode::loadService, this);
  status_timer_ = nh_.createTimer(ros::Duration(1.0), &GpMapperNode::statusTimerCallback, this);
  publishStatus();
  ROS_INFO_STREAM(pnh_.getNamespace() << ": scenario " << world_.scenario().name << " (" << world_.geometry().nx
                                      << " x " << world_.geometry().ny << " cells, |F| = "
                                      << world_.feasibleSet().size() << "), frame " << frame_id_ << ", mean "
                                      << localization::meanKindName(params_.mean) << ", acquisition "
                                      << params_.acquisition << " kappa " << params_.kappa << ", min_batch "
                                      << min_batch_ << " (" << (fixed_batches_ ? "fixed" : "queued")
                                      << " batches), reading queue " << reading_queue_size_ << ", reading log "
                                      << (log_readings_ ? reading_log_path_ : std::string("off")));
  return true;
}

void GpMapperNode::resetModel()
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  // The localizer's agent cell starts at the map centre until the robot pose (robot_frame) is known.
  const world::Cell centre{g.nx / 2, g.ny / 2};
  const world::Cell start = F.cell(static_cast<std::size_t>(std::max(0, F.nearestIndex(centre))));
  localizer_ = std::make_unique<localization::JammerLocalizer>(world_, params_, start);
  for (std::size_t k = 1; k < robots_.size(); ++k)
    localizer_->addRobot(start);
  team_.clear();
  readings_.clear();
  best_rss_ = -std::numeric_limits<double>::infinity();
  last_acquire_ = localization::AcquireResult();
  newest_stamp_ = ros::Time();
  queue_.clear();
  events_.clear();
  duplicates_ = DuplicateReadingFilter(static_cast<std::size_t>(duplicate_window_));
  in_model_since_update_ = 0;
  update_ms_.clear();
  fit_failure_streak_ = 0;
  last_update_threw_ = false;
  last_error_.clear();
  const std::string log = status_.reading_log;
  const std::uint32_t rss = status_.rss_kb;
  status_ = MapperStatus();
  status_.reading_log = log;
  status_.rss_kb = rss;
}

bool GpMapperNode::toMapFrame(const RssReading& msg, double& x, double& y, std::string& why) const
{
  x = msg.position.x;
  y = msg.position.y;
  const std::string& frame = msg.header.frame_id;
  if (frame.empty() || frame == frame_id_ || "/" + frame == frame_id_ || frame == "/" + frame_id_)
    return true;
  try
  {
    const geometry_msgs::TransformStamped t =
        tf_->lookupTransform(frame_id_, frame, msg.header.stamp, ros::Duration(tf_timeout_s_));
    const auto& q = t.transform.rotation;
    const auto& o = t.transform.translation;
    const tf2::Transform T(tf2::Quaternion(q.x, q.y, q.z, q.w), tf2::Vector3(o.x, o.y, o.z));
    const tf2::Vector3 p = T * tf2::Vector3(msg.position.x, msg.position.y, msg.position.z);
    x = p.x();
    y = p.y();
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    why = e.what();
    return false;
  }
}

std::string GpMapperNode::stampProblem(const ros::Time& stamp, const ros::Time& now) const
{
  if (stamp.isZero() || now.isZero())
    return "";  // no stamp (receipt time is used), or sim time before the first /clock message
  const double age = (now - stamp).toSec();
  std::ostringstream why;
  if (age > max_reading_age_s_)
    why << "stamped " << age << " s ago (max_reading_age " << max_reading_age_s_
        << " s; play bags with --clock and use_sim_time)";
  else if (-age > max_reading_future_s_)
    why << "stamped " << -age << " s in the future (max_reading_future " << max_reading_future_s_
        << " s; are the clocks of the machines synchronised?)";
  return why.str();
}

void GpMapperNode::readingCallback(const RssReadingConstPtr& msg)
{
  const ros::Time now = ros::Time::now();
  const std::string stamp_problem = stampProblem(msg->header.stamp, now);
  // The tf2 wait (at most tf_timeout) happens before the lock: the worker and the services never wait for it.
  double x = 0.0, y = 0.0;
  std::string why;
  const bool transformed = stamp_problem.empty() && toMapFrame(*msg, x, y, why);
  world::Reading r;
  r.x = x;
  r.y = y;
  r.rss_dbm = msg->rss_dbm;
  // 0 or NaN = "not reported" (nominal noise, RssReading.msg); negative or inf values are refused below.
  const bool variance_reported = msg->variance != 0.0 && !std::isnan(msg->variance);
  r.variance = variance_reported ? msg->variance : std::numeric_limits<double>::quiet_NaN();
  const ros::Time stamp = msg->header.stamp.isZero() ? now : msg->header.stamp;
  r.time = stamp.toSec();
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    ++status_.received;
    std::uint32_t* rejected = nullptr;  // the counter of the reason, when refused
    std::ostringstream reason;
    if (!stamp_problem.empty())
    {
      rejected = &status_.rejected_stamp;
      reason << stamp_problem;
    }
    else if (!transformed)
    {
      rejected = &status_.rejected_transform;
      reason << "frame '" << msg->header.frame_id << "' has no transform into " << frame_id_ << ": " << why;
    }
    else
      switch (world::checkReading(r, world_.geometry()))
      {
        case world::ReadingValidity::kNonFinite:
          rejected = &status_.rejected_nonfinite;
          reason << "NaN/inf position or value, or |value| > " << world::kMaxAbsDbm << " dBm";
          break;
        case world::ReadingValidity::kBadVariance:
          rejected = &status_.rejected_variance;
          reason << "variance " << msg->variance << " (must be > 0 and finite; 0 or NaN = not reported)";
          break;
        case world::ReadingValidity::kOffMap:
          rejected = &status_.rejected_off_map;
          reason << "outside the grid";
          break;
        case world::ReadingValidity::kValid:
          // The last check: insert() remembers the reading only when it is new, i.e. accepted.
          if (!duplicates_.insert(r))
          {
            rejected = &status_.rejected_duplicate;
            reason << "the same stamp, position and value as an accepted reading (a bag played twice?)";
          }
          break;
      }
    if (rejected != nullptr)
    {
      ++*rejected;
      ++status_.rejected;
      ROS_WARN_STREAM_THROTTLE(1.0, pnh_.getNamespace() << ": reading (" << msg->position.x << ", " << msg->position.y
                                                        << ") in '" << msg->header.frame_id << "' = " << msg->rss_dbm
                                                        << " dBm rejected: " << reason.str() << " (" << *rejected
                                                        << " for this reason, " << status_.rejected
                                                        << " rejected of " << status_.received << " so far)");
    }
    else
    {
      ++status_.accepted;
      if (!variance_reported)
        ++status_.variance_not_reported;
      if (std::isnan(msg->variance))
        ROS_WARN_STREAM_ONCE(pnh_.getNamespace() << ": a reading with variance NaN was read as 'not reported' (the "
                                                 << "model's nominal noise); send 0 for that (RssReading.msg)");
      if (recordReading(r, true))
        ++status_.logged;
      queue_.push_back(Queued{r, stamp, Clock::now()});
      status_.queued = static_cast<std::uint32_t>(queue_.size() + in_update_);
    }
  }
  queue_cv_.notify_one();
  publishStatus();
}

bool GpMapperNode::recordReading(const world::Reading& r, bool log)
{
  LogEvent e{LogEvent::Type::kReading, r};
  events_.push_back(e);
  return log && log_.append(e);
}

void GpMapperNode::addToModel(const std::vector<Queued>& batch)
{
  for (const Queued& q : batch)
  {
    // checkReading() passed in the callback, so the localizer accepts it; a disagreement would be a bug.
    if (localizer_->addReading(q.reading) != localization::ReadingStatus::kAccepted)
    {
      ROS_ERROR_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": the localizer rejected a checked reading ("
                                                         << q.reading.x << ", " << q.reading.y << ")");
      continue;
    }
    readings_.push_back(q.reading);
    best_rss_ = std::max(best_rss_, q.reading.rss_dbm);
    if (q.stamp > newest_stamp_)
      newest_stamp_ = q.stamp;
    ++in_model_since_update_;
  }
}

bool GpMapperNode::ingest()
{
  if (!localizer_->update())
    return false;
  // acquire() computes the acquisition map over F and, with the exploitation steps, the target; aucb_planner plans
  // the path from the tf2 pose. The local step needs to know where the robot is.
  if (!robots_.empty())
    acquireForTeam();
  else
  {
    if (const std::optional<world::Cell> c = robotCell(robot_frame_))
      localizer_->setAgentCell(*c);
    last_acquire_ = localizer_->acquire();
  }
  in_model_since_update_ = 0;
  return true;
}

std::optional<world::Cell> GpMapperNode::robotCell(const std::string& robot_frame) const
{
  try
  {
    const geometry_msgs::TransformStamped t = tf_->lookupTransform(frame_id_, robot_frame, ros::Time(0));
    return world_.geometry().cellAt(t.transform.translation.x, t.transform.translation.y);
  }
  catch (const tf2::TransformException& e)
  {
    ROS_DEBUG_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": no robot pose " << frame_id_ << " -> " << robot_frame
                                                       << " (" << e.what() << "); the model keeps its last agent cell");
  }
  return std::nullopt;
}

void GpMapperNode::acquireForTeam()
{
  for (std::size_t k = 0; k < robots_.size(); ++k)
    if (const std::optional<world::Cell> c = robotCell(robots_[k] + "/" + robot_frame_))
      localizer_->setAgentCell(*c, static_cast<int>(k));
  // Where each robot may be driving: the target its planner reported, and the one it was given last time (its
  // planner may be planning to it right now).
  std::vector<std::vector<world::Cell>> goals(robots_.size());
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    for (std::size_t k = 0; k < robots_.size(); ++k)
      if (goals_[k])
        goals[k].push_back(*goals_[k]);
  }
  for (std::size_t k = 0; k < team_.size() && k < goals.size(); ++k)
    goals[k].push_back(team_[k].target);
  team_ = localization::acquireTeam(*localizer_, goals, coordinated_);
  last_acquire_ = team_.front().acquire;
}

bool GpMapperNode::timedIngest()
{
  bool updated = false;
  std::string error;
  try
  {
    updated = ingest();
  }
  catch (const std::exception& e)
  {
    // Never crash on a numerical failure: keep the readings (they are logged) and try again with the next batch.
    error = e.what();
    ROS_ERROR_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": model update failed: " << error);
  }
  std::lock_guard<std::mutex> lock(queue_mutex_);
  last_update_threw_ = !error.empty();
  if (!error.empty())
    last_error_ = error;
  syncModelCounters();
  return updated;
}

void GpMapperNode::syncModelCounters()
{
  const localization::JammerLocalizer& L = *localizer_;
  const auto refits = static_cast<std::uint32_t>(L.refits());
  const auto failures = static_cast<std::uint32_t>(L.fitFailures());
  if (refits > status_.refits)
  {
    const std::uint32_t failed = failures - std::min(failures, status_.fit_failures);
    // Every refit since the last look failed: the streak goes on; otherwise it restarts with the failed ones.
    fit_failure_streak_ = failed >= refits - status_.refits ? fit_failure_streak_ + static_cast<int>(failed)
                                                            : static_cast<int>(failed);
  }
  status_.readings = static_cast<std::uint32_t>(readings_.size());
  status_.pending = static_cast<std::uint32_t>(in_model_since_update_);
  status_.outside_feasible = static_cast<std::uint32_t>(L.readingCounters().outside_feasible);
  status_.updates = static_cast<std::uint32_t>(L.updates());
  status_.refits = refits;
  status_.fit_failures = failures;
  status_.jammers = static_cast<std::uint32_t>(L.estimates().jammers.size());
  in_update_ = 0;  // the running update's readings are counted in `readings` now
  status_.queued = static_cast<std::uint32_t>(queue_.size());
}

std::shared_ptr<GpMapperNode::Outputs> GpMapperNode::buildOutputs() const
{
  auto out = std::make_shared<Outputs>();
  const ros::Time stamp = newest_stamp_.isZero() ? ros::Time::now() : newest_stamp_;
  const localization::JammerLocalizer& L = *localizer_;
  const Eigen::VectorXd& mean = L.posteriorMean();
  const Eigen::VectorXd& variance = L.posteriorVariance();
  // A team shows robot 0's map (the localizer's is the last robot's); each robot gets its own below.
  const Eigen::VectorXd& acq = team_.empty() ? L.acquisitionMap() : team_.front().acquisition;
  const std::size_t nF = world_.feasibleSet().size();
  for (const localization::TeamTarget& t : team_)
  {
    FloatGridPtr grid = boost::make_shared<FloatGrid>(toFloatGrid(world_, t.acquisition, params_.acquisition, "dBm",
                                                                  frame_id_, stamp, GridEncoding::kFeasibleFloat));
    grid->readings = static_cast<std::uint32_t>(L.readings());
    grid->update = static_cast<std::uint32_t>(L.updates());
    grid->has_target = true;  // the coordinated target (or the robot's own maximum): the planner plans to it
    grid->target = cellCenter(world_.geometry(), t.target);
    out->robot_raw.push_back(grid);
  }

  if (static_cast<std::size_t>(acq.size()) == nF)
  {
    out->raw = boost::make_shared<FloatGrid>(toFloatGrid(world_, acq, params_.acquisition, "dBm", frame_id_, stamp));
    out->raw->readings = static_cast<std::uint32_t>(L.readings());
    out->raw->update = static_cast<std::uint32_t>(L.updates());
    out->raw->has_target = last_acquire_.target.has_value();  // the planner plans to it instead of the argmax
    if (out->raw->has_target)
      out->raw->target = cellCenter(world_.geometry(), *last_acquire_.target);
    GridScale scale;
    nav_msgs::OccupancyGrid grid = toDisplayGrid(world_, acq, "acquisition", "dBm", frame_id_, stamp, display_z_, scale);
    out->acquisition.emplace(std::move(grid), scale);
  }
  if (static_cast<std::size_t>(mean.size()) == nF)
  {
    GridScale scale;
    nav_msgs::OccupancyGrid grid = toDisplayGrid(world_, mean, "mean", "dBm", frame_id_, stamp, display_z_, scale);
    out->mean.emplace(std::move(grid), scale);
  }
  if (static_cast<std::size_t>(variance.size()) == nF)
  {
    GridScale scale;
    const Eigen::VectorXd sd = variance.array().max(0.0).sqrt().matrix();
    nav_msgs::OccupancyGrid grid = toDisplayGrid(world_, sd, "stddev", "dB", frame_id_, stamp, display_z_, scale);
    out->stddev.emplace(std::move(grid), scale);
  }

  const localization::Estimates& e = L.estimates();
  auto point = [&](const localization::Estimate& est) {
    geometry_msgs::PointStamped p;
    p.header.frame_id = frame_id_;
    p.header.stamp = stamp;
    p.point.x = est.x;
    p.point.y = est.y;
    return p;
  };
  if (e.sme.valid)
    out->sme = point(e.sme);
  if (e.boe.valid)
    out->boe = point(e.boe);
  if (e.theta.valid)
    out->theta = point(e.theta);
  out->estimates = toEstimateMsg(e, best_rss_, L.readings(), L.updates(), frame_id_, stamp);
  out->jammers = toJammerPoses(e, frame_id_, stamp, marker_params_.z);
  out->markers = estimateMarkers(world_, e, readings_, frame_id_, stamp, marker_params_);
  return out;
}

void GpMapperNode::publishOutputs(const Outputs& out)
{
  // The planner link first: it is what the latency is about.
  if (out.raw)
  {
    if (acquisition_callback_)
      acquisition_callback_(out.raw);
    acquisition_raw_pub_.publish(FloatGridConstPtr(out.raw));  // intra-process subscribers get the pointer
  }
  for (std::size_t k = 0; k < out.robot_raw.size() && k < robot_raw_pubs_.size(); ++k)
    robot_raw_pubs_[k].publish(FloatGridConstPtr(out.robot_raw[k]));
  if (out.acquisition)
  {
    acquisition_pub_.publish(out.acquisition->first);
    acquisition_scale_pub_.publish(out.acquisition->second);
  }
  if (out.mean)
  {
    mean_pub_.publish(out.mean->first);
    mean_scale_pub_.publish(out.mean->second);
  }
  if (out.stddev)
  {
    stddev_pub_.publish(out.stddev->first);
    stddev_scale_pub_.publish(out.stddev->second);
  }
  if (out.sme)
    estimate_pub_.publish(*out.sme);
  if (out.boe)
    estimate_boe_pub_.publish(*out.boe);
  if (out.theta)
    estimate_theta_pub_.publish(*out.theta);
  estimates_pub_.publish(out.estimates);
  jammers_pub_.publish(out.jammers);
  markers_pub_.publish(out.markers);
}

void GpMapperNode::postOutputs(std::shared_ptr<Outputs> out)
{
  // Published on a ROS thread (roscpp's publish() is thread-safe, but the single-process planner's callback and its
  // timers share one thread and are not). Only the newest outputs wait: when the ROS thread is busy, older maps are
  // superseded instead of piling up.
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (out)
      unpublished_ = std::move(out);
    if (publish_posted_)
      return;
    publish_posted_ = true;
  }
  auto callback = boost::make_shared<FunctionCallback>([this] {
    std::shared_ptr<Outputs> newest;
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      newest = std::move(unpublished_);
      unpublished_.reset();
      publish_posted_ = false;
    }
    if (newest)
      publishOutputs(*newest);
    publishStatus();
  });
  nh_.getCallbackQueue()->addCallback(callback, reinterpret_cast<std::uint64_t>(this));
}

MapperStatus GpMapperNode::status() const
{
  std::lock_guard<std::mutex> lock(queue_mutex_);
  MapperStatus s = status_;
  s.p95_update_ms = update_ms_.percentile(0.95);
  s.max_update_ms = update_ms_.max();
  s.update_window = static_cast<std::uint32_t>(update_ms_.size());
  return s;
}

void GpMapperNode::publishStatus()
{
  MapperStatus s = status();
  s.header.stamp = ros::Time::now();
  s.header.frame_id = frame_id_;
  status_pub_.publish(s);
}

std::size_t GpMapperNode::batchDue(Clock::time_point now, Clock::time_point& next_check) const
{
  next_check = Clock::time_point::max();
  const std::size_t queued = queue_.size();
  if (queued == 0 || stop_)
    return 0;
  const long in_model = static_cast<long>(status_.readings);
  if (in_model + static_cast<long>(queued) < min_readings_)
    return 0;  // the first update waits for min_readings, however long
  // The first update takes what min_readings needs; then min_batch (batching: fixed) or everything queued.
  const std::size_t need =
      static_cast<std::size_t>(std::max<long>(min_batch_, static_cast<long>(min_readings_) - in_model));
  if (queued >= need)
    return fixed_batches_ ? need : queued;
  const Clock::time_point deadline =
      queue_.front().since + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_wait_s_));
  if (now >= deadline)
    return queued;  // a partial batch is not kept waiting forever
  next_check = deadline;
  return 0;
}

void GpMapperNode::workerLoop()
{
  std::unique_lock<std::mutex> queue(queue_mutex_);
  while (!stop_)
  {
    Clock::time_point next_check;
    if (batchDue(Clock::now(), next_check) == 0)
    {
      if (next_check == Clock::time_point::max())
        queue_cv_.wait(queue);
      else
        queue_cv_.wait_until(queue, next_check);
      continue;
    }
    queue.unlock();
    std::shared_ptr<Outputs> out;
    {
      std::lock_guard<std::mutex> model(model_mutex_);  // lock order: model, then queue
      const Clock::time_point t0 = Clock::now();
      std::vector<Queued> batch;
      {
        std::lock_guard<std::mutex> relock(queue_mutex_);
        // A service may have reset the model or replayed a file meanwhile: decide again.
        const std::size_t n = batchDue(Clock::now(), next_check);
        batch.assign(std::make_move_iterator(queue_.begin()),
                     std::make_move_iterator(queue_.begin() + static_cast<std::ptrdiff_t>(n)));
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
        in_update_ = n;  // still `queued` in the status until the update counts them in `readings`
        if (n > 0)
        {
          // Readings of the next batch may be logged already: the mark says how many readings this update takes.
          LogEvent mark{LogEvent::Type::kUpdate, {}};
          mark.count = static_cast<long>(n);
          events_.push_back(mark);
          log_.append(mark);
        }
      }
      if (!batch.empty())
      {
        addToModel(batch);
        const bool updated = timedIngest();
        try
        {
          if (updated)
            out = buildOutputs();
        }
        catch (const std::exception& e)
        {
          ROS_ERROR_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": cannot build the output messages: " << e.what());
        }
        const double ms = msSince(t0);
        std::lock_guard<std::mutex> relock(queue_mutex_);
        if (updated)
        {
          status_.last_update_ms = ms;
          status_.last_update_time = ros::Time::now();
          update_ms_.add(ms);
        }
      }
    }
    postOutputs(out);  // null after a failed update: the status shows it
    queue.lock();
  }
}

void GpMapperNode::replay(const std::string& path, bool log_events)
{
  const LogContents contents = ReadingLog::read(path);
  if (!contents.truncated_tail.empty())
    ROS_WARN_STREAM(pnh_.getNamespace() << ": " << contents.truncated_tail
                                        << " (the node died while writing it); the rest is kept");
  const std::vector<LogEvent> events = ReadingLog::sinceLastReset(contents.events);
  resetModel();
  // Readings wait in `waiting` until an update mark takes them (the oldest first, as many as the mark says); the
  // ones no mark took were not ingested when the file was written: they go to the worker's queue.
  long rejected = 0, failed = 0;
  std::deque<Queued> waiting;
  for (const LogEvent& e : events)
  {
    if (e.type == LogEvent::Type::kReading)
    {
      if (world::checkReading(e.reading, world_.geometry()) != world::ReadingValidity::kValid)
      {
        ++rejected;  // a file written by gp_mapper holds accepted readings only; count hand-edited ones
        continue;
      }
      recordReading(e.reading, log_events);
      duplicates_.insert(e.reading);  // a replayed reading sent again is a duplicate too
      waiting.push_back(Queued{e.reading, ros::Time::now(), Clock::now()});
    }
    else if (e.type == LogEvent::Type::kUpdate)
    {
      events_.push_back(e);
      if (log_events)
        log_.append(e);
      const std::size_t n =
          e.count < 0 ? waiting.size() : std::min(waiting.size(), static_cast<std::size_t>(e.count));
      addToModel(std::vector<Queued>(waiting.begin(), waiting.begin() + static_cast<std::ptrdiff_t>(n)));
      waiting.erase(waiting.begin(), waiting.begin() + static_cast<std::ptrdiff_t>(n));
      try
      {
        ingest();
      }
      catch (const std::exception&)
      {
        ++failed;  // the same failure as when the file was written: its readings wait for the next update
      }
    }
  }
  queue_.insert(queue_.end(), waiting.begin(), waiting.end());
  syncModelCounters();
  std::ostringstream msg;
  msg << pnh_.getNamespace() << ": resumed from " << path << ": " << localizer_->readings() << " readings in "
      << localizer_->updates() << " updates, " << queue_.size() << " queued";
  if (rejected > 0)
    msg << ", " << rejected << " invalid readings skipped";
  if (failed > 0)
    msg << ", " << failed << " updates failed";
  const auto it = contents.state.find("hyperparameters");
  if (it != contents.state.end())
  {
    const std::string now = joinVector(localizer_->model().hyperparameters());
    msg << (now == it->second ? "; hyperparameters identical to the saved state"
                              : "; WARNING: hyperparameters differ from the saved state (" + it->second + " vs " +
                                    now + ")");
  }
  ROS_INFO_STREAM(msg.str());
}

std::map<std::string, std::string> GpMapperNode::stateOf() const
{
  const localization::JammerLocalizer& L = *localizer_;
  std::map<std::string, std::string> s;
  s["scenario"] = scenario_;
  s["frame_id"] = frame_id_;
  s["readings"] = std::to_string(L.readings());
  s["updates"] = std::to_string(L.updates());
  s["refits"] = std::to_string(L.refits());
  s["seed"] = std::to_string(params_.seed);
  s["mean"] = localization::meanKindName(params_.mean);
  s["hyperparameters"] = joinVector(L.model().hyperparameters());
  std::string names;
  for (const std::string& n : L.model().hyperparameterNames())
    names += (names.empty() ? "" : " ") + n;
  s["hyperparameter_names"] = names;
  const localization::Estimates& e = L.estimates();
  if (e.sme.valid)
    s["sme"] = std::to_string(e.sme.x) + " " + std::to_string(e.sme.y);
  if (e.boe.valid)
    s["boe"] = std::to_string(e.boe.x) + " " + std::to_string(e.boe.y);
  if (e.theta.valid)
    s["theta"] = std::to_string(e.theta.x) + " " + std::to_string(e.theta.y);
  return s;
}

void GpMapperNode::statusTimerCallback(const ros::TimerEvent&)
{
  const std::uint32_t rss = residentKb();
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    status_.rss_kb = rss;
  }
  publishStatus();
  diagnostics_->force_update();
}

void GpMapperNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  using diagnostic_msgs::DiagnosticStatus;
  const MapperStatus s = status();
  bool threw = false;
  int streak = 0;
  std::string error;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    threw = last_update_threw_;
    streak = fit_failure_streak_;
    error = last_error_;
  }
  stat.summary(DiagnosticStatus::OK, "ok");
  if (static_cast<int>(s.queued) > diag_queue_warn_)
    stat.mergeSummaryf(DiagnosticStatus::WARN, "behind: %u readings queued (diag_queue_warn %d)", s.queued,
                       diag_queue_warn_);
  if (s.updates > 0 && s.last_update_ms > 1000.0 * diag_update_warn_s_)
    stat.mergeSummaryf(DiagnosticStatus::WARN, "slow update: %.0f ms (diag_update_warn %.3g s)", s.last_update_ms,
                       diag_update_warn_s_);
  if (log_readings_ && s.logged < s.accepted)
    stat.mergeSummaryf(DiagnosticStatus::WARN, "reading log: %u of %u accepted readings not written",
                       s.accepted - s.logged, s.accepted);
  if (streak >= diag_fit_failures_error_)
    stat.mergeSummaryf(DiagnosticStatus::ERROR, "%d consecutive hyperparameter refits failed", streak);
  if (threw)
    stat.mergeSummary(DiagnosticStatus::ERROR, "the last update failed: " + error);
  stat.add("received", s.received);
  stat.add("accepted", s.accepted);
  stat.add("rejected", s.rejected);
  stat.add("rejected_nonfinite", s.rejected_nonfinite);
  stat.add("rejected_variance", s.rejected_variance);
  stat.add("rejected_off_map", s.rejected_off_map);
  stat.add("rejected_transform", s.rejected_transform);
  stat.add("rejected_stamp", s.rejected_stamp);
  stat.add("rejected_duplicate", s.rejected_duplicate);
  stat.add("variance_not_reported", s.variance_not_reported);
  stat.add("logged", s.logged);
  stat.add("queued", s.queued);
  stat.add("in_model", s.readings);
  stat.add("pending", s.pending);
  stat.add("updates", s.updates);
  stat.add("refits", s.refits);
  stat.add("fit_failures", s.fit_failures);
  stat.add("jammers", s.jammers);
  stat.add("consecutive_fit_failures", streak);
  stat.add("last_update_ms", s.last_update_ms);
  stat.add("p95_update_ms", s.p95_update_ms);
  stat.add("max_update_ms", s.max_update_ms);
  stat.add("update_window", s.update_window);
  stat.add("rss_kb", s.rss_kb);
  stat.add("reading_log", s.reading_log);
}

bool GpMapperNode::resetService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  visualization_msgs::MarkerArray markers;
  {
    std::lock_guard<std::mutex> model(model_mutex_);
    std::lock_guard<std::mutex> queue(queue_mutex_);
    const long n = static_cast<long>(readings_.size() + queue_.size());
    resetModel();
    log_.append(LogEvent{LogEvent::Type::kReset, {}});
    markers = estimateMarkers(world_, localizer_->estimates(), readings_, frame_id_, ros::Time::now(), marker_params_);
    res.message = "model reset, " + std::to_string(n) + " readings dropped (they stay in the reading log)";
  }
  markers_pub_.publish(markers);
  publishStatus();
  res.success = true;
  ROS_INFO_STREAM(pnh_.getNamespace() << ": " << res.message);
  return true;
}

bool GpMapperNode::saveService(Save::Request& req, Save::Response& res)
{
  res.path = req.path.empty() ? save_path_ : req.path;
  try
  {
    std::lock_guard<std::mutex> model(model_mutex_);
    std::lock_guard<std::mutex> queue(queue_mutex_);
    ReadingLog::write(res.path, events_, stateOf());
    const auto n = std::count_if(events_.begin(), events_.end(),
                                 [](const LogEvent& e) { return e.type == LogEvent::Type::kReading; });
    res.success = true;
    res.readings = static_cast<std::uint32_t>(n);
    res.message = "saved " + std::to_string(n) + " readings (" + std::to_string(queue_.size()) +
                  " of them queued) and the model state";
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  ROS_INFO_STREAM(pnh_.getNamespace() << ": save " << res.path << ": " << res.message);
  return true;
}

bool GpMapperNode::loadService(Save::Request& req, Save::Response& res)
{
  res.path = req.path.empty() ? save_path_ : req.path;
  std::shared_ptr<Outputs> out;
  try
  {
    std::lock_guard<std::mutex> model(model_mutex_);
    std::lock_guard<std::mutex> queue(queue_mutex_);
    log_.append(LogEvent{LogEvent::Type::kReset, {}});
    replay(res.path, true);
    const std::uint32_t n = static_cast<std::uint32_t>(readings_.size() + queue_.size());
    status_.received = status_.accepted = n;
    status_.logged = log_.isOpen() ? n : 0;
    res.success = true;
    res.readings = n;
    res.message = "loaded " + std::to_string(n) + " readings in " + std::to_string(localizer_->updates()) +
                  " updates";
    if (localizer_->updates() > 0)
      out = buildOutputs();
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  queue_cv_.notify_one();  // replayed readings after the last update mark are queued
  if (out)
    publishOutputs(*out);
  publishStatus();
  return true;
}

}  // namespace active_jammer_localization
