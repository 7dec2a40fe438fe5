// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "active_jammer_localization/ros/timing_window.h"

using active_jammer_localization::TimingWindow;

TEST(TimingWindow, EmptyWindowReportsZero)
{
  const TimingWindow w(10);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(w.percentile(0.95), 0.0);
  EXPECT_EQ(w.max(), 0.0);
}

TEST(TimingWindow, NearestRankPercentiles)
{
  TimingWindow w(100);
  for (int k = 20; k >= 1; --k)  // out of order: 1..20
    w.add(k);
  EXPECT_EQ(w.size(), 20u);
  EXPECT_EQ(w.percentile(0.5), 10.0);   // ceil(0.5 * 20) = 10th value
  EXPECT_EQ(w.percentile(0.95), 19.0);  // ceil(0.95 * 20) = 19th
  EXPECT_EQ(w.percentile(0.0), 1.0);
  EXPECT_EQ(w.max(), 20.0);
}

TEST(TimingWindow, KeepsOnlyTheLastCapacityValues)
{
  TimingWindow w(3);
  for (double v : {100.0, 1.0, 2.0, 3.0})
    w.add(v);
  EXPECT_EQ(w.size(), 3u);
  EXPECT_EQ(w.max(), 3.0);  // 100 fell out of the window
  w.clear();
  EXPECT_TRUE(w.empty());
}
