// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/metrics.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;

TEST(Metrics, BestObservedSkipsNonFiniteAndTakesFirstOnTies)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bestObservedIndex({}), -1);
  EXPECT_EQ(bestObservedIndex({nan, nan}), -1);
  EXPECT_EQ(bestObservedIndex({-90.0, nan, -60.0, -75.0, -60.0}), 2);
}

TEST(Metrics, MeanArgmax)
{
  Eigen::VectorXd m(4);
  m << -80.0, -50.0, std::numeric_limits<double>::quiet_NaN(), -51.0;
  EXPECT_EQ(meanArgmax(m), 1);
  EXPECT_EQ(meanArgmax(Eigen::VectorXd()), -1);
}

TEST(Metrics, CellErrorIsDistanceFromCellCentre)
{
  world::GridGeometry g;
  g.resolution = 2.0;
  g.origin_x = -10.0;
  g.origin_y = 4.0;
  g.nx = 10;
  g.ny = 10;
  // Cell (2, 1) has its centre at (-5, 7); the jammer at (-2, 11) is 3-4-5 away.
  EXPECT_NEAR(cellError(g, world::Cell{2, 1}, -2.0, 11.0), 5.0, 1e-12);
  EXPECT_NEAR(cellError(g, world::Cell{2, 1}, -5.0, 7.0), 0.0, 1e-12);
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
}
