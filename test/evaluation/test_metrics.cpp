// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/metrics.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;

namespace
{
field::Jammer jammerAt(double x, double y)
{
  field::Jammer j;
  j.position = {x, y, 3.0};
  return j;
}
}  // namespace

TEST(Metrics, DistanceToTheNearestJammerInThePlane)
{
  const std::vector<field::Jammer> two{jammerAt(0.0, 0.0), jammerAt(10.0, 0.0)};
  EXPECT_NEAR(nearestJammerDistance(two, 3.0, 4.0), 5.0, 1e-12);  // z is ignored
  EXPECT_NEAR(nearestJammerDistance(two, 7.0, 4.0), 5.0, 1e-12);  // the second one is nearer
  EXPECT_NEAR(nearestJammerDistance(two, 10.0, 0.0), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(nearestJammerDistance({}, 1.0, 1.0)));
}

TEST(Metrics, EstimateErrorIsNanForAnInvalidEstimate)
{
  const std::vector<field::Jammer> one{jammerAt(-2.0, 11.0)};
  localization::Estimate e;
  e.x = -5.0;
  e.y = 7.0;
  EXPECT_TRUE(std::isnan(estimateError(e, one)));
  e.valid = true;
  EXPECT_NEAR(estimateError(e, one), 5.0, 1e-12);  // 3-4-5
  EXPECT_TRUE(std::isnan(estimateError(e, {})));    // jammers: []
}

TEST(Metrics, QuantilesInterpolateLikeNumpy)
{
  // numpy.percentile([4, 1, 3, 2], [25, 50, 75]) = 1.75, 2.5, 3.25
  const Quantiles q = quantiles({4.0, 1.0, 3.0, 2.0, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(q.count, 4);
  EXPECT_NEAR(q.q25, 1.75, 1e-12);
  EXPECT_NEAR(q.median, 2.5, 1e-12);
  EXPECT_NEAR(q.q75, 3.25, 1e-12);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  EXPECT_NEAR(quantile({7.0}, 0.9), 7.0, 1e-12);
  const Quantiles none = quantiles({std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.median));
}
