// SPDX-License-Identifier: BSD-3-Clause
// rostest: the bounded soak of test_soak.test: reading_streamer -> gp_mapper, no reading dropped.
#include <active_jammer_localization/MapperStatus.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>

#include <map>
#include <mutex>
#include <sstream>
#include <string>

#include "ros_test_support.h"

namespace ajl = active_jammer_localization;
using ajl_ros_test::waitUntil;

namespace
{
/** Every status gp_mapper publishes (checked one by one), the streamer's count and the mapper's diagnostics. */
class Observer
{
public:
  Observer()
  {
    ros::NodeHandle nh;
    status_sub_ = nh.subscribe<ajl::MapperStatus>("gp_mapper/status", 100000, [this](const ajl::MapperStatus::ConstPtr& s) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++statuses_;
      const std::uint32_t rejected = s->rejected_nonfinite + s->rejected_variance + s->rejected_off_map +
                                     s->rejected_transform + s->rejected_stamp + s->rejected_duplicate;
      if (s->received != s->accepted + rejected || s->rejected != rejected || s->logged != s->accepted)
      {
        ++violations_;
        std::ostringstream m;
        m << "received " << s->received << ", accepted " << s->accepted << ", rejected " << rejected << ", logged "
          << s->logged;
        first_violation_ = first_violation_.empty() ? m.str() : first_violation_;
      }
      status_ = s;
    });
    sent_sub_ = nh.subscribe<std_msgs::UInt32>("reading_streamer/sent", 1, [this](const std_msgs::UInt32::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      sent_ = static_cast<long>(m->data);
    });
    diag_sub_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
          for (const auto& st : a->status)
          {
            if (st.name.find("gp_mapper") == std::string::npos)
              continue;
            std::lock_guard<std::mutex> lock(mutex_);
            diag_level_ = st.level;
            diag_.clear();
            for (const auto& kv : st.values)
              diag_[kv.key] = kv.value;
          }
        });
  }

  mutable std::mutex mutex_;
  ajl::MapperStatus::ConstPtr status_;
  long statuses_ = 0;
  long violations_ = 0;
  std::string first_violation_;
  long sent_ = -1;
  int diag_level_ = -1;
  std::map<std::string, std::string> diag_;

private:
  ros::Subscriber status_sub_, sent_sub_, diag_sub_;
};
}  // namespace

TEST(Soak, NoReadingIsDropped)
{
  ros::NodeHandle pnh("~");
  int expected_sent = 0;
  double timeout_s = 170.0;
  ASSERT_TRUE(pnh.getParam("expected_sent", expected_sent));
  pnh.getParam("timeout_s", timeout_s);
  Observer o;
  const ros::WallTime start = ros::WallTime::now();
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(o.mutex_);
        return o.sent_ >= 0;
      },
      timeout_s))
      << "reading_streamer did not finish streaming";
  const double left = timeout_s - (ros::WallTime::now() - start).toSec();
  long sent = 0;
  {
    std::lock_guard<std::mutex> lock(o.mutex_);
    sent = o.sent_;
  }
  EXPECT_EQ(sent, expected_sent) << "the streamer sends rate x duration readings";
  // Quiet: everything sent has arrived and the mapper's queue is empty.
  const bool quiet = waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(o.mutex_);
        const auto& s = o.status_;
        return s && static_cast<long>(s->received) >= sent && s->queued == 0 && s->pending == 0;
      },
      std::max(left, 10.0));
  std::lock_guard<std::mutex> lock(o.mutex_);
  ASSERT_TRUE(o.status_) << "no gp_mapper/status";
  const ajl::MapperStatus s = *o.status_;
  EXPECT_TRUE(quiet) << "the mapper did not catch up: received " << s.received << " of " << sent << ", queued "
                     << s.queued;
  const std::uint32_t rejected = s.rejected;
  EXPECT_EQ(static_cast<long>(s.received), sent) << "readings dropped before the callback";
  EXPECT_EQ(s.received, s.accepted + rejected);
  EXPECT_EQ(s.logged, s.accepted);
  EXPECT_EQ(s.readings, s.accepted) << "accepted readings missing in the model";
  EXPECT_EQ(s.queued, 0u);
  EXPECT_GT(s.accepted, 0u);
  EXPECT_GT(s.updates, 0u);
  EXPECT_GT(s.update_window, 0u);
  EXPECT_LE(s.p95_update_ms, s.max_update_ms);
  EXPECT_GT(s.rss_kb, 0u);
  EXPECT_GT(o.statuses_, 0);
  EXPECT_EQ(o.violations_, 0) << "statuses broke received == accepted + rejected or logged == accepted, first: "
                              << o.first_violation_;
}

TEST(Soak, DiagnosticsCarryTheCounters)
{
  Observer o;
  std::uint32_t received = 0;
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(o.mutex_);
        if (!o.status_ || o.diag_.empty())
          return false;
        received = o.status_->received;
        const auto it = o.diag_.find("received");
        return it != o.diag_.end() && it->second == std::to_string(received);
      },
      30.0))
      << "no /diagnostics status of gp_mapper with the status's received count";
  std::lock_guard<std::mutex> lock(o.mutex_);
  for (const char* key : {"accepted", "logged", "queued", "in_model", "updates", "p95_update_ms", "rss_kb"})
    EXPECT_EQ(o.diag_.count(key), 1u) << key;
  EXPECT_EQ(o.diag_["queued"], "0");
  EXPECT_EQ(o.diag_["in_model"], o.diag_["accepted"]);
  EXPECT_GE(o.diag_level_, 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_soak");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
