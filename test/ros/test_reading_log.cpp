// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "active_jammer_localization/ros/reading_log.h"

namespace ajl = active_jammer_localization;
using ajl::LogEvent;
using ajl::ReadingLog;

namespace
{
std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "/ajl_test_reading_log_" + name;
}

LogEvent reading(double x, double rss)
{
  LogEvent e{LogEvent::Type::kReading, {}};
  e.reading.x = x;
  e.reading.y = 0.25;
  e.reading.rss_dbm = rss;
  e.reading.time = 12.5;
  return e;
}

LogEvent update(long count)
{
  LogEvent e{LogEvent::Type::kUpdate, {}};
  e.count = count;
  return e;
}
}  // namespace

TEST(ReadingLog, UpdateMarksCarryTheirCount)
{
  EXPECT_EQ(ReadingLog::format(update(3)), "U,3");
  EXPECT_EQ(ReadingLog::format(update(-1)), "U");  // format 1: every reading not yet ingested
  EXPECT_EQ(ReadingLog::format(LogEvent{LogEvent::Type::kReset, {}}), "X");
}

TEST(ReadingLog, AppendedEventsReadBackInOrder)
{
  const std::string path = tempPath("append.csv");
  std::remove(path.c_str());
  {
    ReadingLog log;
    log.open(path);
    EXPECT_TRUE(log.append(reading(1.0, -60.0)));
    EXPECT_TRUE(log.append(reading(2.0, -61.5)));
    EXPECT_TRUE(log.append(update(1)));  // the second reading belongs to the next batch
    EXPECT_TRUE(log.append(update(1)));
  }
  const ajl::LogContents c = ReadingLog::read(path);
  ASSERT_EQ(c.events.size(), 4u);
  EXPECT_EQ(c.events[0].type, LogEvent::Type::kReading);
  EXPECT_EQ(c.events[1].reading.x, 2.0);
  EXPECT_EQ(c.events[1].reading.rss_dbm, -61.5);
  EXPECT_TRUE(std::isnan(c.events[1].reading.variance));
  EXPECT_EQ(c.events[2].type, LogEvent::Type::kUpdate);
  EXPECT_EQ(c.events[2].count, 1);
}

TEST(ReadingLog, ClosedLogReportsNothingWritten)
{
  ReadingLog log;
  EXPECT_FALSE(log.append(reading(1.0, -60.0)));
}

TEST(ReadingLog, FormatOneMarksAndBadCountsAreParsedOrNamed)
{
  const std::string path = tempPath("format1.csv");
  {
    std::ofstream out(path);
    out << "# ajl-reading-log/1\nR,1,2,3,-60,nan\nU\nX\n";
  }
  const ajl::LogContents c = ReadingLog::read(path);
  ASSERT_EQ(c.events.size(), 3u);
  EXPECT_EQ(c.events[1].type, LogEvent::Type::kUpdate);
  EXPECT_EQ(c.events[1].count, -1);
  EXPECT_EQ(ReadingLog::sinceLastReset(c.events).size(), 0u);
  {
    std::ofstream out(path);
    out << "R,1,2,3,-60,nan\nU,-2\n";
  }
  try
  {
    ReadingLog::read(path);
    FAIL() << "a negative count was accepted";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
}

TEST(ReadingLog, IncompleteLastLineIsSkippedAndNamed)
{
  const std::string path = tempPath("cut.csv");
  {
    std::ofstream out(path);
    // The last reading parses ("-6" is a number) but lost its newline and the end of its variance mid-write.
    out << "# ajl-reading-log/2\nR,1,2,3,-60,nan\nU,1\nR,2,4,5,-61,1.5\nR,3,6,7,-62,-6";
  }
  const ajl::LogContents c = ReadingLog::read(path);
  ASSERT_EQ(c.events.size(), 3u);
  EXPECT_EQ(c.events[2].reading.rss_dbm, -61.0);
  EXPECT_NE(c.truncated_tail.find(path + ":5"), std::string::npos) << c.truncated_tail;
  EXPECT_NE(c.truncated_tail.find("incomplete last line"), std::string::npos) << c.truncated_tail;

  {
    std::ofstream out(path);
    out << "R,1,2,3,-60,nan\nU,1\n";
  }
  const ajl::LogContents whole = ReadingLog::read(path);
  EXPECT_EQ(whole.events.size(), 2u);
  EXPECT_TRUE(whole.truncated_tail.empty()) << whole.truncated_tail;
}

TEST(ReadingLog, OpenCutsAnIncompleteLastLineSoAppendedEventsStayWhole)
{
  const std::string path = tempPath("cut_append.csv");
  {
    std::ofstream out(path);
    out << "# ajl-reading-log/2\nR,1,2,3,-60,nan\nR,2,4";
  }
  {
    ReadingLog log;
    EXPECT_EQ(log.open(path), std::string("R,2,4").size());
    EXPECT_TRUE(log.append(reading(9.0, -50.0)));
  }
  const ajl::LogContents c = ReadingLog::read(path);
  EXPECT_TRUE(c.truncated_tail.empty()) << c.truncated_tail;
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_EQ(c.events[1].reading.x, 9.0);
  ReadingLog again;
  EXPECT_EQ(again.open(path), 0u);  // a file ending in a newline is left alone
}
