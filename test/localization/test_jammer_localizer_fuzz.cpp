// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of the reading path (JammerLocalizer::addReading + update + acquire) with random and extreme readings:
// NaN, inf, huge, denormal and negative-zero fields, identical positions, off-map points: docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "fuzz_support.h"
#include "localization_fixtures.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;

namespace
{
using ajl_localization_test::tinyWorld;

double extreme(ajl_fuzz::Rng& rng)
{
  static const double v[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             1e308,
                             -1e308,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(),
                             -0.0,
                             0.0,
                             1e-300,
                             2147483648.0,
                             -2147483649.0,
                             9.3e18};
  return v[rng.below(sizeof(v) / sizeof(v[0]))];
}

/** A reading: mostly plausible, each field extreme with some probability; positions on F, repeated, or off-map. */
world::Reading randomReading(ajl_fuzz::Rng& rng, const world::WorldModel& w, const world::Reading& previous)
{
  const world::GridGeometry& g = w.geometry();
  const world::FeasibleSet& F = w.feasibleSet();
  world::Reading r;
  const std::size_t where = rng.below(10);
  if (where < 2)
  {
    r.x = previous.x;  // identical position
    r.y = previous.y;
  }
  else if (where < 3)
  {
    r.x = g.origin_x + (rng.unit() * 3.0 - 1.0) * g.width();  // anywhere, often off the map
    r.y = g.origin_y + (rng.unit() * 3.0 - 1.0) * g.height();
  }
  else
  {
    const world::Cell c = F.cell(rng.below(F.size()));
    r.x = g.centerX(c.i) + (rng.unit() - 0.5) * g.resolution;
    r.y = g.centerY(c.j) + (rng.unit() - 0.5) * g.resolution;
  }
  if (rng.chance(5))
    r.x = extreme(rng);
  if (rng.chance(5))
    r.y = extreme(rng);
  const std::size_t level = rng.below(20);
  r.rss_dbm = level == 0 ? extreme(rng)
                         : level == 1 ? -200.0 : level == 2 ? 60.0 : level < 6 ? -110.0 : -100.0 + 60.0 * rng.unit();
  r.variance = rng.chance(70) ? std::numeric_limits<double>::quiet_NaN() : rng.chance(50) ? extreme(rng) : 2.5;
  r.time = rng.chance(10) ? extreme(rng) : previous.time + 1.0;
  return r;
}

std::string checkEstimate(const Estimate& e, const world::GridGeometry& g, const char* name)
{
  if (e.valid && (!g.contains(e.cell) || !std::isfinite(e.x) || !std::isfinite(e.y)))
    return std::string(name) + " estimate off the grid or non-finite";
  return "";
}
}  // namespace

TEST(JammerLocalizerFuzz, RandomAndExtremeReadingsNeverCrashOrThrow)
{
  const world::WorldModel& w = tinyWorld();
  // Each case fits a GP: a tenth of the loaders' case count.
  const std::size_t cases = std::max<std::size_t>(1, ajl_fuzz::fuzzCases(3000) / 10);
  const ajl_fuzz::Totals t = ajl_fuzz::runFuzz("reading_path", cases, [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
    LocalizerParams p = k % 2 == 0 ? paperProfile() : bestProfile();
    p.seed = static_cast<unsigned>(k + 1);
    std::vector<world::Reading> readings;
    world::Reading last = [&] {
      world::Reading r;
      const world::Cell c = w.feasibleSet().cell(0);
      r.x = w.geometry().centerX(c.i);
      r.y = w.geometry().centerY(c.j);
      return r;
    }();
    const std::size_t n = 1 + rng.below(rng.chance(10) ? 120 : 25);
    for (std::size_t i = 0; i < n; ++i)
    {
      last = randomReading(rng, w, last);
      readings.push_back(last);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g\n", last.x, last.y, last.rss_dbm, last.variance,
                    last.time);
      in += buf;
    }
    const std::size_t batches = 1 + rng.below(3);
    return ajl_fuzz::mustNotThrow([&]() -> std::string {
          JammerLocalizer loc(w, p, w.feasibleSet().cell(0));
          long accepted = 0;
          for (std::size_t i = 0; i < readings.size(); ++i)
          {
            accepted += loc.addReading(readings[i]) == ReadingStatus::kAccepted ? 1 : 0;
            if ((i + 1) % (readings.size() / batches + 1) == 0 || i + 1 == readings.size())
            {
              if (loc.update())  // acquire() needs an ingested reading (documented; RegressionAcquireBeforeAnyReading)
                loc.acquire();
            }
          }
          const ReadingCounters& c = loc.readingCounters();
          if (c.accepted != accepted || c.accepted + c.rejected_nonfinite + c.rejected_off_map !=
                                            static_cast<long>(readings.size()))
            return "reading counters do not add up";
          const Estimates& e = loc.estimates();
          std::string bad = checkEstimate(e.boe, w.geometry(), "boe");
          if (bad.empty())
            bad = checkEstimate(e.sme, w.geometry(), "sme");
          if (bad.empty() && accepted > 0 && !e.boe.valid)
            return "accepted readings but no best-observed estimate";
          return bad;
    });
  });
  EXPECT_EQ(t.faults, 0u);
  EXPECT_EQ(t.valid, t.cases);
}

TEST(JammerLocalizerFuzz, RegressionFarFiniteReadingIsOffMap)
{
  // Finite but 1e300 m away: cellAt converted floor(1e300 / resolution) to int (undefined) before the fix.
  const world::WorldModel& w = tinyWorld();
  JammerLocalizer loc(w, paperProfile(), w.feasibleSet().cell(0));
  for (const double far : {1e300, -1e300, 3e9, -std::numeric_limits<double>::max()})
  {
    world::Reading r;
    r.x = far;
    r.y = w.geometry().centerY(0);
    r.rss_dbm = -70.0;
    EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedOffMap) << far;
    std::swap(r.x, r.y);
    EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedOffMap) << far;
  }
  EXPECT_EQ(loc.readingCounters().rejected_off_map, 8);
  EXPECT_FALSE(w.geometry().contains(w.geometry().cellAt(std::numeric_limits<double>::quiet_NaN(), 0.0)));
}

TEST(JammerLocalizerFuzz, RegressionAcquireBeforeAnyReadingIsAClearError)
{
  // Every reading rejected, then acquire(): before the fix a bare "mean/variance sizes (0, 0) differ" from the
  // acquisition function.
  const world::WorldModel& w = tinyWorld();
  JammerLocalizer loc(w, paperProfile(), w.feasibleSet().cell(0));
  world::Reading r;
  r.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedNonFinite);
  EXPECT_FALSE(loc.update());
  try
  {
    loc.acquire();
    ADD_FAILURE() << "acquire() without data did not throw";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("no reading ingested yet"), std::string::npos) << e.what();
  }
}
