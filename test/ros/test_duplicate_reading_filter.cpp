// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>

#include "active_jammer_localization/ros/duplicate_reading_filter.h"

namespace ajl = active_jammer_localization;
using ajl::DuplicateReadingFilter;

namespace
{
ajl::world::Reading reading(double time, double rss)
{
  ajl::world::Reading r;
  r.x = 3.5;
  r.y = -2.0;
  r.rss_dbm = rss;
  r.time = time;  // variance NaN: not reported
  return r;
}
}  // namespace

TEST(DuplicateReadingFilter, RefusesABitIdenticalReadingOnly)
{
  DuplicateReadingFilter f(10);
  EXPECT_TRUE(f.insert(reading(1.0, -60.0)));
  EXPECT_FALSE(f.insert(reading(1.0, -60.0)));  // NaN variance equals itself: the same message again
  EXPECT_TRUE(f.contains(reading(1.0, -60.0)));
  EXPECT_TRUE(f.insert(reading(1.0, -60.5)));   // another value at the same stamp
  EXPECT_TRUE(f.insert(reading(1.5, -60.0)));   // the same value later
  ajl::world::Reading moved = reading(1.0, -60.0);
  moved.x = 3.6;
  EXPECT_TRUE(f.insert(moved));
  ajl::world::Reading reported = reading(1.0, -60.0);
  reported.variance = 2.0;
  EXPECT_TRUE(f.insert(reported));
  EXPECT_EQ(f.size(), 5u);
}

TEST(DuplicateReadingFilter, ForgetsTheOldestBeyondItsWindow)
{
  DuplicateReadingFilter f(3);
  for (int k = 0; k < 5; ++k)
    EXPECT_TRUE(f.insert(reading(k, -60.0)));
  EXPECT_EQ(f.size(), 3u);
  EXPECT_TRUE(f.insert(reading(0, -60.0)));   // forgotten
  EXPECT_FALSE(f.insert(reading(4, -60.0)));  // still remembered
  f.clear();
  EXPECT_EQ(f.size(), 0u);
  EXPECT_TRUE(f.insert(reading(4, -60.0)));
}

TEST(DuplicateReadingFilter, WindowZeroChecksNothing)
{
  DuplicateReadingFilter f(0);
  EXPECT_TRUE(f.insert(reading(1.0, -60.0)));
  EXPECT_TRUE(f.insert(reading(1.0, -60.0)));
  EXPECT_FALSE(f.contains(reading(1.0, -60.0)));
  EXPECT_EQ(f.size(), 0u);
}
