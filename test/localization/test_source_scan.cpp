// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/source_scan.h"
#include "open_field_fixtures.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;
using namespace ajl_localization_test;

namespace
{
/** The list's test level at every cell beside the estimates found. */
Eigen::VectorXd testLevels(const OpenGrid& w, const PeakFinder& peaks, const std::vector<const JammerEstimate*>& found)
{
  Eigen::VectorXd level(static_cast<Eigen::Index>(w.F.size()));
  for (Eigen::Index k = 0; k < level.size(); ++k)
    level[k] = peaks.testLevel(found, w.x(static_cast<int>(k)), w.y(static_cast<int>(k)));
  return level;
}

/** Two equal free-space jammers 50 m apart on an open 180 x 120 m grid. */
struct TwoSources
{
  OpenGrid w{90, 60};
  Source a{50.0, 60.0, -10.0};
  Source b{100.0, 60.0, -10.0};
  PeakFinder peaks{w.F, w.g, PeakParams{}, kFloor};
  SourceScan scan{w.F, w.g, peaks, kFloor};

  /** The scan with the list's test levels of found. */
  SourceCandidate best(const std::vector<PeakReading>& r, const std::vector<const JammerEstimate*>& found,
                       const std::function<bool(int)>& candidate) const
  {
    return scan.best(r, found, testLevels(w, peaks, found), candidate);
  }

  double distanceTo(int k, const Source& s) const { return std::hypot(w.x(k) - s.x, w.y(k) - s.y); }

  /** Readings of f on every 11th cell farther than `clear_m` from b, and at a's cell (the best reading). */
  std::vector<PeakReading> readings(const Eigen::VectorXd& f, double clear_m) const
  {
    std::vector<PeakReading> r;
    for (int k = 0; k < static_cast<int>(w.F.size()); k += 11)
      if (distanceTo(k, b) > clear_m)
        r.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), f[k]});
    const int ka = w.at(a.x, a.y);
    r.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(ka)), f[ka]});
    return r;
  }

  /** The finished estimate at a. */
  JammerEstimate foundA(const Eigen::VectorXd& f) const
  {
    const int ka = w.at(a.x, a.y);
    JammerEstimate e;
    e.boe.valid = e.sme.valid = true;
    e.boe.cell = e.sme.cell = w.F.cell(static_cast<std::size_t>(ka));
    e.boe.x = e.sme.x = w.x(ka);
    e.boe.y = e.sme.y = w.y(ka);
    e.peak_dbm = f[ka];
    return e;
  }
};

bool anyCell(int) { return true; }
}  // namespace

TEST(SourceScan, FindsASecondJammerFromItsShoulder)
{
  // No reading within 8 m of b: the readings around it stand above a's envelope, and one more source near b
  // explains them; with b absent nothing stands above it.
  const TwoSources s;
  const Eigen::VectorXd f = field(s.w, {s.a, s.b});
  const JammerEstimate found = s.foundA(f);
  const SourceCandidate c = s.best(s.readings(f, 8.0), {&found}, anyCell);
  ASSERT_GE(c.cell, 0);
  EXPECT_LT(s.distanceTo(c.cell, s.b), 6.0);
  EXPECT_GT(c.gain_db2, 0.0);
  EXPECT_NEAR(c.power_dbm, s.b.peak_dbm - 20.0 * std::log10(2.0), 6.0);  // its level at r0 = 2 m

  const Eigen::VectorXd f1 = field(s.w, {s.a});
  const JammerEstimate found1 = s.foundA(f1);
  EXPECT_EQ(s.best(s.readings(f1, 8.0), {&found1}, anyCell).cell, -1);
}

TEST(SourceScan, OnlyProposesCandidateCellsAndNeedsAFoundJammer)
{
  const TwoSources s;
  const Eigen::VectorXd f = field(s.w, {s.a, s.b});
  const JammerEstimate found = s.foundA(f);
  std::vector<PeakReading> r = s.readings(f, 8.0);
  const SourceCandidate all = s.best(r, {&found}, anyCell);
  ASSERT_GE(all.cell, 0);
  // A non-finite reading changes nothing.
  r.push_back(PeakReading{s.w.F.cell(0), std::numeric_limits<double>::quiet_NaN()});
  const SourceCandidate with_nan = s.best(r, {&found}, anyCell);
  EXPECT_EQ(with_nan.cell, all.cell);
  EXPECT_DOUBLE_EQ(with_nan.gain_db2, all.gain_db2);
  // Cells near b excluded: the candidate lies elsewhere.
  const SourceCandidate away = s.best(r, {&found}, [&](int k) { return s.distanceTo(k, s.b) > 10.0; });
  if (away.cell >= 0)
  {
    EXPECT_GT(s.distanceTo(away.cell, s.b), 10.0);
  }
  EXPECT_EQ(s.best(r, {}, anyCell).cell, -1);
  // Cells whose test level is not finite are not proposed; a level vector of the wrong size is an error.
  Eigen::VectorXd level = testLevels(s.w, s.peaks, {&found});
  level[all.cell] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(s.scan.best(r, {&found}, level, anyCell).cell, all.cell);
  EXPECT_THROW(s.scan.best(r, {&found}, Eigen::VectorXd::Zero(3), anyCell), std::invalid_argument);
}

TEST(SourceScan, FitsTheEnvelopeAndLeavesBlockedReadingsOut)
{
  // A street-canyon decay (exponent 1.6 from -16 dBm at 2 m), every third reading 25 dB lower (blocked).
  const OpenGrid w(120, 100);
  const PeakFinder peaks(w.F, w.g, PeakParams{}, kFloor);
  const SourceScan scan(w.F, w.g, peaks, kFloor);
  const double sx = w.x(w.at(80.0, 100.0)), sy = w.y(w.at(80.0, 100.0));
  auto canyon = [&](int k) {
    return -16.0 - 16.0 * std::log10(std::max(std::hypot(w.x(k) - sx, w.y(k) - sy), 2.0) / 2.0);
  };
  std::vector<PeakReading> r;
  int n = 0;
  for (int k = 0; k < static_cast<int>(w.F.size()); k += 13, ++n)
    r.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), canyon(k) - (n % 3 == 0 ? 25.0 : 0.0)});
  const SourceEnvelope e = scan.fitEnvelope(sx, sy, -16.0, r);
  EXPECT_NEAR(e.exponent, 1.6, 0.05);
  EXPECT_NEAR(e.power_dbm, -16.0, 0.5);
  // The scan on the unblocked readings finds nothing: the fitted envelope explains them (free space would not).
  std::vector<PeakReading> clear;
  for (int k = 0; k < static_cast<int>(w.F.size()); k += 13)
    clear.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), canyon(k)});
  JammerEstimate found;
  found.boe.valid = found.sme.valid = true;
  found.boe.cell = found.sme.cell = w.g.cellAt(sx, sy);
  found.boe.x = found.sme.x = sx;
  found.boe.y = found.sme.y = sy;
  found.peak_dbm = -16.0;
  EXPECT_EQ(scan.best(clear, {&found}, testLevels(w, peaks, {&found}), anyCell).cell, -1);
  // Fewer than three readings: free space through the best reading.
  const SourceEnvelope few = scan.fitEnvelope(sx, sy, -16.0, {r[0], r[1]});
  EXPECT_DOUBLE_EQ(few.exponent, 2.0);
  EXPECT_DOUBLE_EQ(few.power_dbm, -16.0);
}
