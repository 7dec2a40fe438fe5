// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of the reading log / save file (ReadingLog::read, what resume_from replays; ROS-free, no master needed) and
// a write -> read round trip of random events with extreme values: docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "active_jammer_localization/ros/reading_log.h"
#include "../fuzz_support.h"
#include "../test_support.h"

namespace ajl = active_jammer_localization;

namespace
{
/** Extreme and ordinary doubles a reading may carry (denormals included: %.17g writes them, so they must read back). */
double extremeValue(ajl_fuzz::Rng& rng)
{
  static const double v[] = {0.0,
                             -0.0,
                             1.5,
                             -87.25,
                             1e308,
                             -1e308,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             -4.9406564584124654e-320,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  return rng.chance(30) ? (rng.unit() - 0.5) * std::pow(10.0, static_cast<double>(rng.below(40)) - 20.0)
                        : v[rng.below(sizeof(v) / sizeof(v[0]))];
}

bool sameDouble(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

std::vector<ajl::LogEvent> randomEvents(ajl_fuzz::Rng& rng)
{
  std::vector<ajl::LogEvent> events(rng.below(20));
  for (ajl::LogEvent& e : events)
  {
    const std::size_t kind = rng.below(10);
    e.type = kind == 0 ? ajl::LogEvent::Type::kReset
                       : kind < 3 ? ajl::LogEvent::Type::kUpdate : ajl::LogEvent::Type::kReading;
    if (e.type == ajl::LogEvent::Type::kReading)
    {
      e.reading.time = extremeValue(rng);
      e.reading.x = extremeValue(rng);
      e.reading.y = extremeValue(rng);
      e.reading.rss_dbm = extremeValue(rng);
      e.reading.variance = extremeValue(rng);
    }
  }
  return events;
}

/** "" when b is the same event list as a, bit for bit (NaN equals NaN). */
std::string compareEvents(const std::vector<ajl::LogEvent>& a, const std::vector<ajl::LogEvent>& b)
{
  if (a.size() != b.size())
    return "read back " + std::to_string(b.size()) + " events of " + std::to_string(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    const auto &x = a[k].reading, &y = b[k].reading;
    if (a[k].type != b[k].type ||
        (a[k].type == ajl::LogEvent::Type::kReading &&
         !(sameDouble(x.time, y.time) && sameDouble(x.x, y.x) && sameDouble(x.y, y.y) &&
           sameDouble(x.rss_dbm, y.rss_dbm) && sameDouble(x.variance, y.variance))))
      return "event " + std::to_string(k) + " differs: wrote '" + ajl::ReadingLog::format(a[k]) + "', read '" +
             ajl::ReadingLog::format(b[k]) + "'";
  }
  return "";
}
}  // namespace

TEST(ReadingLogFuzz, MutatedLogsGiveEventsOrAClearError)
{
  ajl_test_support::TempDir d("ajl_fuzz_log");
  const std::string path = d.file("readings.csv");
  // Seeds: a save file (state lines, readings, updates, a reset) and a plain log, both written by the writer.
  std::vector<std::string> seeds;
  {
    ajl_fuzz::Rng rng(7);
    for (int s = 0; s < 2; ++s)
    {
      std::vector<ajl::LogEvent> events = randomEvents(rng);
      ajl::LogEvent r;
      r.reading = {-12.5, 40.25, -71.0, 2.5, 123.0};
      events.push_back(r);
      ajl::LogEvent u;
      u.type = ajl::LogEvent::Type::kUpdate;
      events.push_back(u);
      std::map<std::string, std::string> state;
      if (s == 0)
        state = {{"agent_cell", "12 7"}, {"updates", "3"}};
      ajl::ReadingLog::write(path, events, state);
      seeds.push_back(ajl_fuzz::readBytes(path));
    }
  }
  const ajl_fuzz::Totals t =
      ajl_fuzz::runFuzz("reading_log", ajl_fuzz::fuzzCases(5000), [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
        ajl_fuzz::Mutator m(rng);
        in = k < seeds.size() ? seeds[k] : m.mutate(seeds[k % seeds.size()]);
        ajl_fuzz::writeBytes(path, in);
        // ReadingLog documents std::runtime_error itself (not a subclass) naming the file and the line.
        return ajl_fuzz::classify<std::runtime_error>(
            [&]() -> std::string {
              const ajl::LogContents c = ajl::ReadingLog::read(path);
              return c.events.size() <= in.size() ? "" : "more events than bytes";
            },
            path, true, true);
      });
  ajl_fuzz::expectCleanRun(t, seeds.size());
}

TEST(ReadingLogFuzz, WrittenEventsWithExtremeValuesReadBackBitForBit)
{
  ajl_test_support::TempDir d("ajl_fuzz_log");
  const std::string path = d.file("save.csv");
  const ajl_fuzz::Totals t = ajl_fuzz::runFuzz(
      "reading_log_roundtrip", ajl_fuzz::fuzzCases(2000), [&](std::size_t, ajl_fuzz::Rng& rng, std::string& in) {
        const std::vector<ajl::LogEvent> events = randomEvents(rng);
        ajl::ReadingLog::write(path, events, {});
        in = ajl_fuzz::readBytes(path);
        return ajl_fuzz::classify<std::runtime_error>(
            [&] { return compareEvents(events, ajl::ReadingLog::read(path).events); }, path, true, true);
      });
  EXPECT_EQ(t.faults + t.errors, 0u);  // every written file reads back
}

TEST(ReadingLogFuzz, RegressionDenormalValuesReadBack)
{
  ajl_test_support::TempDir d("ajl_fuzz_log");
  ajl_test_support::writeText(d.file("log.csv"), "# ajl-reading-log/1\nR,4.9406564584124654e-324,1,2,-80,nan\n");
  const ajl::LogContents c = ajl::ReadingLog::read(d.file("log.csv"));
  ASSERT_EQ(c.events.size(), 1u);
  EXPECT_EQ(c.events[0].reading.time, std::numeric_limits<double>::denorm_min());
}
