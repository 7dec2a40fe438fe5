// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>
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

namespace
{
std::vector<Eigen::Vector2d> points(std::initializer_list<std::pair<double, double>> xy)
{
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : xy)
    out.emplace_back(p.first, p.second);
  return out;
}
}  // namespace

TEST(Metrics, OspaOfEmptySets)
{
  const SetErrors none = setErrors({}, {});
  EXPECT_DOUBLE_EQ(none.ospa_m, 0.0);  // both empty
  EXPECT_TRUE(none.found.empty());
  const SetErrors missed = setErrors({jammerAt(0.0, 0.0), jammerAt(5.0, 5.0)}, {});
  EXPECT_DOUBLE_EQ(missed.ospa_m, kOspaCutoffM);  // one set empty: the cutoff
  EXPECT_EQ(missed.assigned, (std::vector<int>{-1, -1}));
  const SetErrors ghost = setErrors({}, points({{1.0, 1.0}}));
  EXPECT_DOUBLE_EQ(ghost.ospa_m, 20.0);
  EXPECT_EQ(ghost.jammers, 0);
  EXPECT_EQ(ghost.estimates, 1);
}

TEST(Metrics, OspaAndFoundOnHandComputedSets)
{
  const std::vector<field::Jammer> two{jammerAt(0.0, 0.0), jammerAt(10.0, 0.0)};
  // Both found: (1 + 2) / 2.
  SetErrors s = setErrors(two, points({{10.0, 2.0}, {1.0, 0.0}}));
  EXPECT_DOUBLE_EQ(s.ospa_m, 1.5);
  EXPECT_EQ(s.assigned, (std::vector<int>{1, 0}));
  EXPECT_EQ(s.found, (std::vector<int>{0, 1}));
  // One estimate: (1 + 20 for the missed one) / 2; only jammer 1 found.
  s = setErrors(two, points({{9.0, 0.0}}));
  EXPECT_DOUBLE_EQ(s.ospa_m, 10.5);
  EXPECT_EQ(s.found, (std::vector<int>{1}));
  // Three estimates for two jammers: (0 + 0 + 20) / 3.
  s = setErrors(two, points({{0.0, 0.0}, {10.0, 0.0}, {50.0, 50.0}}));
  EXPECT_NEAR(s.ospa_m, 20.0 / 3.0, 1e-12);
  // Beyond the cutoff a distance counts as 20 m, and 3 m is the found radius (inclusive).
  s = setErrors({jammerAt(0.0, 0.0)}, points({{50.0, 0.0}}));
  EXPECT_DOUBLE_EQ(s.ospa_m, 20.0);
  EXPECT_TRUE(s.found.empty());
  s = setErrors({jammerAt(0.0, 0.0)}, points({{3.0, 0.0}}));
  EXPECT_EQ(s.found, (std::vector<int>{0}));
  s = setErrors({jammerAt(0.0, 0.0)}, points({{3.01, 0.0}}));
  EXPECT_TRUE(s.found.empty());
}

TEST(Metrics, TheAssignmentIsOptimalNotGreedy)
{
  // Jammer 0 is nearest to e0 (1.2 m), but pairing it with e1 (1.5 m) frees e0 for jammer 1 (0.8 m): 2.3 m in all
  // against 1.2 + 3.5 = 4.7 m, and both are found (greedy would find one).
  const std::vector<field::Jammer> two{jammerAt(0.0, 0.0), jammerAt(2.0, 0.0)};
  const SetErrors s = setErrors(two, points({{1.2, 0.0}, {-1.5, 0.0}}));
  EXPECT_EQ(s.assigned, (std::vector<int>{1, 0}));
  EXPECT_NEAR(s.ospa_m, 2.3 / 2.0, 1e-12);
  EXPECT_EQ(s.found, (std::vector<int>{0, 1}));
}
