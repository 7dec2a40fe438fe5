// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/reading_streamer_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/UInt32.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/ros/field_simulator_node.h"
#include "active_jammer_localization/ros/localizer_conversions.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/ros/timing_window.h"

namespace active_jammer_localization
{
ReadingStreamerNode::ReadingStreamerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

bool ReadingStreamerNode::loadParams()
{
  const ParamReader r(pnh_, kReadingStreamer);
  try
  {
    scenario_ = r.get<std::string>("scenario");
    base_frame_ = r.get<std::string>("base_frame");
    status_topic_ = r.get<std::string>("status_topic");
    rate_hz_ = r.get<double>("rate");
    duration_s_ = r.get<double>("duration");
    speed_ = r.get<double>("speed");
    use_tf_ = r.get<bool>("use_tf");
    tf_jitter_m_ = r.get<double>("tf_jitter");
    quiet_timeout_s_ = r.get<double>("quiet_timeout");
    seed_ = r.get<int>("seed");
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": " << e.what());
    return false;
  }
  r.warnUnknownKeys();
  return true;
}

bool ReadingStreamerNode::initialize()
{
  if (!loadParams())
    return false;
  try
  {
    world_ = world::WorldModel::load(scenario_);
    sim_ = std::make_unique<field::MeasurementSimulator>(
        field::GroundTruth::load(world_).field(), field::MeasurementParams::fromScenario(world_.scenario().measurement),
        static_cast<std::uint32_t>(seed_));
    receiver_z_ = world_.groundZ() + world_.scenario().measurement.receiver_height;
    planning::StrategyParams walk;
    walk.budget_steps = 50.0;  // steps per draw of the walk
    walk_ = planning::makeSamplingStrategy("rm", walk);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": cannot load scenario '" << scenario_ << "' and its field: " << e.what());
    return false;
  }
  const world::FeasibleSet& F = world_.feasibleSet();
  if (F.empty())
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": scenario '" << scenario_ << "' has no free cell to drive on");
    return false;
  }
  rng_.seed(static_cast<std::mt19937::result_type>(seed_));
  agent_ = std::uniform_int_distribution<int>(0, static_cast<int>(F.size()) - 1)(rng_);

  reading_pub_ = nh_.advertise<RssReading>("readings", 1000);
  sent_pub_ = pnh_.advertise<std_msgs::UInt32>("sent", 1, true);
  status_sub_ = nh_.subscribe(status_topic_, 10000, &ReadingStreamerNode::statusCallback, this);
  if (use_tf_)
    tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  return true;
}

void ReadingStreamerNode::statusCallback(const MapperStatus::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = msg;
  if (msg->updates > 0)
    update_ms_[msg->updates] = msg->last_update_ms;  // every status after an update carries its time
}

void ReadingStreamerNode::advance(double& x, double& y)
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const double resolution = world_.geometry().resolution;
  progress_m_ += speed_ / rate_hz_;
  for (;;)
  {
    if (ahead_.empty())
    {
      const planning::StrategyResult walk = walk_->next(F, agent_, planning::FeasibleVector(), rng_);
      ahead_.assign(walk.path.begin() + (walk.path.size() > 1 ? 1 : 0), walk.path.end());
      if (ahead_.empty() || (ahead_.size() == 1 && ahead_.front() == agent_))
      {
        ahead_.clear();
        progress_m_ = 0.0;  // an isolated cell: stand still
        break;
      }
    }
    if (progress_m_ < resolution)
      break;
    progress_m_ -= resolution;  // 4-neighbour steps: one cell size each
    agent_ = ahead_.front();
    ahead_.erase(ahead_.begin());
  }
  const world::Cell a = F.cell(static_cast<std::size_t>(agent_));
  const world::GridGeometry& g = world_.geometry();
  x = g.centerX(a.i);
  y = g.centerY(a.j);
  if (!ahead_.empty())
  {
    const world::Cell b = F.cell(static_cast<std::size_t>(ahead_.front()));
    const double t = progress_m_ / resolution;
    x += t * (g.centerX(b.i) - x);
    y += t * (g.centerY(b.j) - y);
  }
}

int ReadingStreamerNode::run()
{
  const ros::WallTime wait_end = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && reading_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < wait_end)
    ros::WallDuration(0.05).sleep();
  if (reading_pub_.getNumSubscribers() == 0)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": nobody subscribes " << reading_pub_.getTopic() << " within 60 s");
    return 1;
  }
  ROS_INFO_STREAM(pnh_.getNamespace() << ": streaming " << rate_hz_ << " readings/s for " << duration_s_ << " s on "
                                      << world_.scenario().name << " at " << speed_ << " m/s"
                                      << (use_tf_ ? ", readings in " + base_frame_ + " with tf2 jitter " +
                                                        std::to_string(tf_jitter_m_) + " m"
                                                  : std::string(", readings in the map frame")));
  const std::string map_frame = world_.scenario().frame_id.empty() ? "map" : world_.scenario().frame_id;
  std::normal_distribution<double> jitter(0.0, tf_jitter_m_);
  auto sendPose = [&](double x, double y, const ros::Time& stamp) {
    tf_broadcaster_->sendTransform(toPlanarTransform(map_frame, base_frame_, x, y, 0.0, stamp));
  };
  if (use_tf_)
  {
    // The start pose for 1 s first: the readings subscription can be up before the mapper's tf2 listener is
    // connected to /tf, and a reading older than the listener's first transform can never be transformed.
    const world::Cell a = world_.feasibleSet().cell(static_cast<std::size_t>(agent_));
    for (int k = 0; k < 20 && ros::ok(); ++k)
    {
      sendPose(world_.geometry().centerX(a.i), world_.geometry().centerY(a.j), ros::Time::now());
      ros::WallDuration(0.05).sleep();
    }
  }
  const long total = std::lround(rate_hz_ * duration_s_);
  std::vector<std::pair<int, std::uint32_t>> rss_by_minute;  // (minute, kB)
  std::uint32_t sent = 0;
  const ros::WallTime start = ros::WallTime::now();
  for (long k = 0; k < total && ros::ok(); ++k)
  {
    // Absolute schedule: a late tick does not shift the ones after it, so the rate holds on average.
    const ros::WallTime due = start + ros::WallDuration(static_cast<double>(k) / rate_hz_);
    const ros::WallTime now_wall = ros::WallTime::now();
    if (due > now_wall)
      (due - now_wall).sleep();
    double x = 0.0, y = 0.0;
    advance(x, y);
    world::Reading r = sim_->readAt(x, y);
    const ros::Time stamp = ros::Time::now();
    if (use_tf_)
    {
      const double jx = tf_jitter_m_ > 0.0 ? jitter(rng_) : 0.0;
      const double jy = tf_jitter_m_ > 0.0 ? jitter(rng_) : 0.0;
      sendPose(x + jx, y + jy, stamp);
      r.x = 0.0;  // at the robot frame's origin: gp_mapper transforms it
      r.y = 0.0;
    }
    RssReading msg = toRssReadingMsg(r, use_tf_ ? base_frame_ : map_frame, stamp, use_tf_ ? 0.0 : receiver_z_);
    reading_pub_.publish(msg);
    ++sent;
    const int minute = static_cast<int>((ros::WallTime::now() - start).toSec() / 60.0);
    if (minute > static_cast<int>(rss_by_minute.size()))
    {
      std::lock_guard<std::mutex> lock(mutex_);
      rss_by_minute.emplace_back(minute, status_ ? status_->rss_kb : 0u);
      ROS_INFO_STREAM(pnh_.getNamespace() << ": " << minute << " min, " << sent << " sent, mapper RSS "
                                          << rss_by_minute.back().second << " kB, queued "
                                          << (status_ ? status_->queued : 0u));
    }
  }
  const double streamed_s = (ros::WallTime::now() - start).toSec();
  std_msgs::UInt32 sent_msg;
  sent_msg.data = sent;
  sent_pub_.publish(sent_msg);

  // Quiet period: every sent reading received and nothing left in the mapper's queue.
  const ros::WallTime quiet_end = ros::WallTime::now() + ros::WallDuration(quiet_timeout_s_);
  MapperStatus::ConstPtr s;
  for (;;)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      s = status_;
    }
    const bool quiet = s && s->received >= sent && s->queued == 0 && s->pending == 0;
    if (quiet || !ros::ok() || ros::WallTime::now() > quiet_end)
      break;
    ros::WallDuration(0.1).sleep();
  }
  const double quiet_s = (ros::WallTime::now() - start).toSec() - streamed_s;
  if (!s)
  {
    ROS_FATAL_STREAM(pnh_.getNamespace() << ": no status on " << status_sub_.getTopic());
    return 1;
  }
  TimingWindow times(update_ms_.size() + 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& u : update_ms_)
      times.add(u.second);
  }
  const std::uint32_t rejected = s->rejected;
  const bool log_on = !s->reading_log.empty();
  std::ostringstream problems;
  if (s->received != sent)
    problems << " received " << s->received << " != sent " << sent << ";";
  if (s->received != s->accepted + rejected)
    problems << " received != accepted + rejected;";
  if (log_on && s->logged != s->accepted)
    problems << " logged " << s->logged << " != accepted " << s->accepted << ";";
  if (s->readings != s->accepted || s->queued != 0)
    problems << " in model " << s->readings << " != accepted " << s->accepted << " (queued " << s->queued << ");";

  std::printf("reading_streamer: sent %u readings in %.1f s (%.1f/s asked %.1f), %s, scenario %s\n", sent, streamed_s,
              sent / std::max(streamed_s, 1e-9), rate_hz_,
              use_tf_ ? ("tf2 jitter " + std::to_string(tf_jitter_m_) + " m").c_str() : "map frame",
              world_.scenario().name.c_str());
  std::printf("  mapper after %.1f s quiet: received %u, accepted %u, rejected %u (non-finite %u, variance %u, off map "
              "%u, transform %u, stamp %u, duplicate %u), logged %u, in model %u, queued %u, updates %u, refits %u, "
              "fit failures %u\n",
              quiet_s, s->received, s->accepted, rejected, s->rejected_nonfinite, s->rejected_variance,
              s->rejected_off_map, s->rejected_transform, s->rejected_stamp, s->rejected_duplicate, s->logged,
              s->readings, s->queued, s->updates, s->refits, s->fit_failures);
  std::printf("  dropped: %ld\n", static_cast<long>(sent) - static_cast<long>(s->received));
  std::printf("  update time [ms] over the %zu updates seen (of %u): p50 %.1f  p95 %.1f  max %.1f\n", times.size(),
              s->updates, times.percentile(0.5), times.percentile(0.95), times.max());
  std::printf("  mapper RSS [kB]:");
  for (const auto& m : rss_by_minute)
    std::printf(" %d min %u,", m.first, m.second);
  std::printf(" end %u\n", s->rss_kb);
  const std::string p = problems.str();
  std::printf("  result: %s\n", p.empty() ? "OK, 0 readings dropped" : ("FAILED:" + p).c_str());
  std::fflush(stdout);
  return p.empty() ? 0 : 1;
}

}  // namespace active_jammer_localization
