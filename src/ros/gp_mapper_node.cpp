// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/gp_mapper_node.h"

#include <geometry_msgs/PointStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/exceptions.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace
{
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
}  // namespace

GpMapperNode::GpMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh, std::shared_ptr<tf2_ros::Buffer> tf)
  : nh_(nh), pnh_(pnh), tf_(std::move(tf))
{
  if (!tf_)
  {
    tf_ = std::make_shared<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_);
  }
}

bool GpMapperNode::loadParams()
{
  const ParamReader r(pnh_, kGpMapper);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    frame_id_ = r.getOptional<std::string>("frame_id").value_or("");
    robot_frame_ = r.get<std::string>("robot_frame");
    tf_timeout_s_ = r.get<double>("tf_timeout");
    min_batch_ = r.get<int>("min_batch");
    min_readings_ = r.get<int>("min_readings");
    max_wait_s_ = r.get<double>("max_wait");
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
  try
  {
    resetModel();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": cannot create the localizer: " << e.what());
    return false;
  }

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
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, latch);
  status_pub_ = pnh_.advertise<MapperStatus>("status", 10, latch);

  try
  {
    if (!resume_from_.empty())
      replay(resume_from_, false);
    if (log_readings_)
    {
      const bool same_file = !resume_from_.empty() && resume_from_ == reading_log_path_;
      log_.open(reading_log_path_);
      if (!same_file)
      {
        // A new session in an existing log starts with a reset mark; a resumed one repeats what it replayed.
        log_.append(LogEvent{LogEvent::Type::kReset, {}});
        for (const LogEvent& e : events_)
          log_.append(e);
      }
      status_.reading_log = reading_log_path_;
    }
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  if (localizer_->updates() > 0)
    publishOutputs();

  // A large queue: readings are never dropped while an update runs.
  reading_sub_ = nh_.subscribe("readings", 1000, &GpMapperNode::readingCallback, this);
  reset_srv_ = pnh_.advertiseService("reset", &GpMapperNode::resetService, this);
  save_srv_ = pnh_.advertiseService("save", &GpMapperNode::saveService, this);
  load_srv_ = pnh_.advertiseService("load", &GpMapperNode::loadService, this);
  flush_timer_ = nh_.createTimer(ros::Duration(std::min(0.1, max_wait_s_)), &GpMapperNode::flushTimerCallback, this);
  status_timer_ = nh_.createTimer(ros::Duration(1.0), &GpMapperNode::statusTimerCallback, this);
  publishStatus();
  ROS_INFO_STREAM(pnh_.getNamespace() << ": scenario " << world_.scenario().name << " (" << world_.geometry().nx
                                      << " x " << world_.geometry().ny << " cells, |F| = "
                                      << world_.feasibleSet().size() << "), frame " << frame_id_ << ", mean "
                                      << localization::meanKindName(params_.mean) << ", acquisition "
                                      << params_.acquisition << " kappa " << params_.kappa << ", min_batch "
                                      << min_batch_ << ", reading log "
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
  events_.clear();
  readings_.clear();
  pending_ = 0;
  best_rss_ = -std::numeric_limits<double>::infinity();
  last_acquire_ = localization::AcquireResult();
  const std::string log = status_.reading_log;
  status_ = MapperStatus();
  status_.reading_log = log;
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

void GpMapperNode::readingCallback(const RssReadingConstPtr& msg)
{
  ++status_.received;
  double x = 0.0, y = 0.0;
  std::string why;
  if (!toMapFrame(*msg, x, y, why))
  {
    ++status_.rejected_transform;
    ROS_WARN_STREAM_THROTTLE(1.0, pnh_.getNamespace() << ": reading in frame '" << msg->header.frame_id
                                                      << "' rejected, no transform into " << frame_id_ << ": " << why
                                                      << " (" << status_.rejected_transform << " so far)");
    publishStatus();
    return;
  }
  world::Reading r;
  r.x = x;
  r.y = y;
  r.rss_dbm = msg->rss_dbm;
  // 0 = "not reported" (nominal noise); negative or inf values reach the core, which rejects them.
  r.variance = msg->variance == 0.0 ? std::numeric_limits<double>::quiet_NaN() : msg->variance;
  r.time = msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec();
  const localization::ReadingStatus s = localizer_->addReading(r);
  if (s != localization::ReadingStatus::kAccepted)
  {
    const bool off_map = s == localization::ReadingStatus::kRejectedOffMap;
    if (off_map)
      ++status_.rejected_off_map;
    else
      ++status_.rejected_nonfinite;
    ROS_WARN_STREAM_THROTTLE(1.0, pnh_.getNamespace()
                                      << ": reading (" << x << ", " << y << ") = " << msg->rss_dbm << " dBm, variance "
                                      << msg->variance << " rejected: "
                                      << (off_map ? "outside the grid" : "NaN/inf value or invalid variance") << " ("
                                      << status_.rejected_off_map << " off map, " << status_.rejected_nonfinite
                                      << " non-finite so far)");
    publishStatus();
    return;
  }
  const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  if (pending_ == 0 || stamp > newest_stamp_)
    newest_stamp_ = stamp;
  queue(r, true);
  if (pending_ >= min_batch_ && static_cast<long>(readings_.size()) >= min_readings_)
    updateAndPublish();
  else
    publishStatus();
}

void GpMapperNode::queue(const world::Reading& r, bool log)
{
  // The core already holds the reading (addReading); remember it for markers, the log and save.
  LogEvent e{LogEvent::Type::kReading, r};
  events_.push_back(e);
  if (log)
    log_.append(e);
  readings_.push_back(r);
  best_rss_ = std::max(best_rss_, r.rss_dbm);
  if (pending_ == 0)
    pending_since_ = ros::Time::now();
  ++pending_;
}

bool GpMapperNode::ingest()
{
  if (!localizer_->update())
    return false;
  // acquire() computes the acquisition map over F and, with the exploitation steps, the target; aucb_planner plans
  // the path from the tf2 pose. The local step needs to know where the robot is.
  try
  {
    const geometry_msgs::TransformStamped t = tf_->lookupTransform(frame_id_, robot_frame_, ros::Time(0));
    localizer_->setAgentCell(world_.geometry().cellAt(t.transform.translation.x, t.transform.translation.y));
  }
  catch (const tf2::TransformException& e)
  {
    ROS_DEBUG_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": no robot pose " << frame_id_ << " -> " << robot_frame_
                                                       << " (" << e.what() << "); the model keeps its last agent cell");
  }
  last_acquire_ = localizer_->acquire();
  pending_ = 0;
  events_.push_back(LogEvent{LogEvent::Type::kUpdate, {}});
  return true;
}

void GpMapperNode::updateAndPublish()
{
  const auto t0 = std::chrono::steady_clock::now();
  bool updated = false;
  try
  {
    updated = ingest();
  }
  catch (const std::exception& e)
  {
    // Never crash on a numerical failure: keep the readings (they are logged) and try again with the next batch.
    ROS_ERROR_STREAM_THROTTLE(5.0, pnh_.getNamespace() << ": model update failed: " << e.what());
  }
  if (!updated)
    return;
  log_.append(LogEvent{LogEvent::Type::kUpdate, {}});
  publishOutputs();
  status_.last_update_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  publishStatus();
}

void GpMapperNode::publishOutputs()
{
  const ros::Time now = ros::Time::now();
  const ros::Time stamp = newest_stamp_.isZero() ? now : newest_stamp_;
  const localization::JammerLocalizer& L = *localizer_;
  const Eigen::VectorXd mean = L.posteriorMean();
  const Eigen::VectorXd variance = L.posteriorVariance();
  const Eigen::VectorXd& acq = L.acquisitionMap();
  const std::size_t nF = world_.feasibleSet().size();

  // The planner link first: it is what the latency is about.
  if (static_cast<std::size_t>(acq.size()) == nF)
  {
    FloatGridPtr raw =
        boost::make_shared<FloatGrid>(toFloatGrid(world_, acq, params_.acquisition, "dBm", frame_id_, stamp));
    raw->readings = static_cast<std::uint32_t>(L.readings());
    raw->update = static_cast<std::uint32_t>(L.updates());
    raw->has_target = last_acquire_.target.has_value();  // the planner plans to it instead of the argmax
    if (raw->has_target)
      raw->target = cellCenter(world_.geometry(), *last_acquire_.target);
    if (acquisition_callback_)
      acquisition_callback_(raw);
    acquisition_raw_pub_.publish(FloatGridConstPtr(raw));  // intra-process subscribers get the pointer
    GridScale scale;
    acquisition_pub_.publish(toDisplayGrid(world_, acq, "acquisition", "dBm", frame_id_, stamp, display_z_, scale));
    acquisition_scale_pub_.publish(scale);
  }
  if (static_cast<std::size_t>(mean.size()) == nF)
  {
    GridScale scale;
    mean_pub_.publish(toDisplayGrid(world_, mean, "mean", "dBm", frame_id_, stamp, display_z_, scale));
    mean_scale_pub_.publish(scale);
  }
  if (static_cast<std::size_t>(variance.size()) == nF)
  {
    GridScale scale;
    const Eigen::VectorXd sd = variance.array().max(0.0).sqrt().matrix();
    stddev_pub_.publish(toDisplayGrid(world_, sd, "stddev", "dB", frame_id_, stamp, display_z_, scale));
    stddev_scale_pub_.publish(scale);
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
    estimate_pub_.publish(point(e.sme));
  if (e.boe.valid)
    estimate_boe_pub_.publish(point(e.boe));
  if (e.theta.valid)
    estimate_theta_pub_.publish(point(e.theta));
  estimates_pub_.publish(toEstimateMsg(e, best_rss_, L.readings(), L.updates(), frame_id_, stamp));
  markers_pub_.publish(estimateMarkers(world_, e, readings_, frame_id_, stamp, marker_params_));
}

void GpMapperNode::publishStatus()
{
  const localization::JammerLocalizer& L = *localizer_;
  status_.header.stamp = ros::Time::now();
  status_.header.frame_id = frame_id_;
  status_.accepted = static_cast<std::uint32_t>(L.readingCounters().accepted);
  status_.outside_feasible = static_cast<std::uint32_t>(L.readingCounters().outside_feasible);
  status_.readings = static_cast<std::uint32_t>(L.readings());
  status_.pending = static_cast<std::uint32_t>(pending_);
  status_.updates = static_cast<std::uint32_t>(L.updates());
  status_.refits = static_cast<std::uint32_t>(L.refits());
  status_.fit_failures = static_cast<std::uint32_t>(L.fitFailures());
  status_pub_.publish(status_);
}

void GpMapperNode::replay(const std::string& path, bool log_events)
{
  const LogContents contents = ReadingLog::read(path);
  const std::vector<LogEvent> events = ReadingLog::sinceLastReset(contents.events);
  resetModel();
  long rejected = 0;
  for (const LogEvent& e : events)
  {
    if (e.type == LogEvent::Type::kReading)
    {
      if (localizer_->addReading(e.reading) != localization::ReadingStatus::kAccepted)
      {
        ++rejected;  // a file written by gp_mapper holds accepted readings only; count hand-edited ones
        continue;
      }
      queue(e.reading, log_events);
    }
    else if (e.type == LogEvent::Type::kUpdate)
    {
      if (ingest() && log_events)
        log_.append(e);
    }
  }
  newest_stamp_ = ros::Time::now();
  std::ostringstream msg;
  msg << pnh_.getNamespace() << ": resumed from " << path << ": " << localizer_->readings() << " readings in "
      << localizer_->updates() << " updates, " << pending_ << " pending";
  if (rejected > 0)
    msg << ", " << rejected << " invalid readings skipped";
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

void GpMapperNode::flushTimerCallback(const ros::TimerEvent&)
{
  // A partial batch is not kept waiting forever.
  if (pending_ > 0 && static_cast<long>(readings_.size()) >= min_readings_ &&
      (ros::Time::now() - pending_since_).toSec() >= max_wait_s_)
    updateAndPublish();
}

void GpMapperNode::statusTimerCallback(const ros::TimerEvent&)
{
  publishStatus();
}

bool GpMapperNode::resetService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const long n = localizer_->readings() + pending_;
  resetModel();
  log_.append(LogEvent{LogEvent::Type::kReset, {}});
  markers_pub_.publish(
      estimateMarkers(world_, localizer_->estimates(), readings_, frame_id_, ros::Time::now(), marker_params_));
  publishStatus();
  res.success = true;
  res.message = "model reset, " + std::to_string(n) + " readings dropped (they stay in the reading log)";
  ROS_INFO_STREAM(pnh_.getNamespace() << ": " << res.message);
  return true;
}

bool GpMapperNode::saveService(Save::Request& req, Save::Response& res)
{
  res.path = req.path.empty() ? save_path_ : req.path;
  try
  {
    ReadingLog::write(res.path, events_, stateOf());
    res.success = true;
    res.readings = static_cast<std::uint32_t>(readings_.size());
    res.message = "saved " + std::to_string(readings_.size()) + " readings and the model state";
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
  try
  {
    log_.append(LogEvent{LogEvent::Type::kReset, {}});
    replay(res.path, true);
    res.success = true;
    res.readings = static_cast<std::uint32_t>(readings_.size());
    res.message = "loaded " + std::to_string(readings_.size()) + " readings in " +
                  std::to_string(localizer_->updates()) + " updates";
    if (localizer_->updates() > 0)
      publishOutputs();
    publishStatus();
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

}  // namespace active_jammer_localization
