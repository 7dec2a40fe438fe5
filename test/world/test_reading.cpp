// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "active_jammer_localization/world/reading.h"

using active_jammer_localization::world::checkReading;
using active_jammer_localization::world::GridGeometry;
using active_jammer_localization::world::kMaxAbsDbm;
using active_jammer_localization::world::Reading;
using active_jammer_localization::world::ReadingValidity;

namespace
{
GridGeometry geometry()
{
  GridGeometry g;
  g.nx = 4;
  g.ny = 3;
  g.resolution = 2.0;
  g.origin_x = -1.0;
  return g;
}

Reading at(double x, double y)
{
  Reading r;
  r.x = x;
  r.y = y;
  r.rss_dbm = -60.0;
  return r;
}
}  // namespace

TEST(Reading, InsideTheGridIsValidWithOrWithoutAReportedVariance)
{
  Reading r = at(0.0, 0.5);
  EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kValid);
  r.variance = 3.0;
  EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kValid);
  // The grid's far corner is still inside: [-1, 7) x [0, 6).
  EXPECT_EQ(checkReading(at(6.99, 5.99), geometry()), ReadingValidity::kValid);
}

TEST(Reading, NonFiniteValuesAndBadVariancesAreRejected)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkReading(at(nan, 0.0), geometry()), ReadingValidity::kNonFinite);
  EXPECT_EQ(checkReading(at(0.0, inf), geometry()), ReadingValidity::kNonFinite);
  Reading r = at(0.0, 0.0);
  r.rss_dbm = nan;
  EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kNonFinite);
  for (double v : {0.0, -1.0, inf})
  {
    r = at(0.0, 0.0);
    r.variance = v;
    EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kBadVariance) << "variance " << v;
  }
  // No receiver reports more than kMaxAbsDbm in magnitude: implausible values are refused, the bound itself is not.
  for (double v : {kMaxAbsDbm + 1.0, -kMaxAbsDbm - 1.0, 1e300})
  {
    r = at(0.0, 0.0);
    r.rss_dbm = v;
    EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kNonFinite) << "value " << v;
  }
  r = at(0.0, 0.0);
  r.rss_dbm = -kMaxAbsDbm;
  EXPECT_EQ(checkReading(r, geometry()), ReadingValidity::kValid);
}

TEST(Reading, OutsideTheGridIsOffMap)
{
  EXPECT_EQ(checkReading(at(-1.01, 0.0), geometry()), ReadingValidity::kOffMap);
  EXPECT_EQ(checkReading(at(7.0, 1.0), geometry()), ReadingValidity::kOffMap);
  EXPECT_EQ(checkReading(at(0.0, 6.0), geometry()), ReadingValidity::kOffMap);
}
