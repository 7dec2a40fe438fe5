// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/merged_readings.h"

using namespace active_jammer_localization::gp;

TEST(MergedReadings, KeepsTheWeightedSufficientStatisticsOfEveryCell)
{
  MergedReadings t(2);
  Eigen::MatrixXd X(6, 2);
  X << 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, -0.0, 0.0;  // the last row is the first cell (-0 == 0)
  Eigen::VectorXd y(6), w(6);
  y << -70, -60, -72, -65, -62, -71;
  w << 1, 1, 10, 1, 2, 1;
  const std::vector<Eigen::Index> cells = t.add(X, y, w);
  EXPECT_EQ(cells, (std::vector<Eigen::Index>{0, 1, 0, 0, 1, 0}));
  ASSERT_EQ(t.cells(), 2);
  EXPECT_EQ(t.readings(), 6);
  EXPECT_EQ(t.count(0), 4);
  EXPECT_EQ(t.count(1), 2);

  // Cell 0: readings -70 (w 1), -72 (w 10), -65 (w 1), -71 (w 1).
  const double p0 = 1 + 0.1 + 1 + 1, m0 = (-70 - 7.2 - 65 - 71) / p0;
  EXPECT_NEAR(t.mean(0), m0, 1e-12);
  EXPECT_NEAR(t.noiseScale(0), 1.0 / p0, 1e-15);
  const double ss0 = std::pow(-70 - m0, 2) + std::pow(-72 - m0, 2) / 10 + std::pow(-65 - m0, 2) + std::pow(-71 - m0, 2);
  EXPECT_NEAR(t.scatter(0), ss0, 1e-10);
  const double m1 = (-60 - 31.0) / 1.5;
  EXPECT_NEAR(t.mean(1), m1, 1e-12);
  EXPECT_NEAR(t.scatter(1), std::pow(-60 - m1, 2) + std::pow(-62 - m1, 2) / 2, 1e-10);

  // The standardisation is that of the readings (unweighted, population std), not of the cell means.
  EXPECT_NEAR(t.readingMean(), y.mean(), 1e-12);
  EXPECT_NEAR(t.readingStd(), std::sqrt((y.array() - y.mean()).square().mean()), 1e-12);
  const TargetScaling s = t.scaling();
  EXPECT_NEAR(s.offset, y.mean(), 1e-12);
  EXPECT_EQ(t.scaling(false).scale, 1.0);

  const ReplicateTerms r = t.replicates(t.all(), s);
  EXPECT_EQ(r.extra_readings, 4);
  EXPECT_NEAR(r.scatter_db2, t.scatter(0) + t.scatter(1), 1e-10);
  EXPECT_NEAR(r.log_scale, 0.5 * std::log(1.0 / p0) - 0.5 * std::log(10.0) + 0.5 * std::log(1.0 / 1.5) -
                               0.5 * std::log(2.0),
              1e-12);
  // A subset has the terms of its cells only.
  EXPECT_EQ(t.replicates({1}, s).extra_readings, 1);

  Eigen::MatrixXd Xr;
  Eigen::VectorXd yr, wr;
  t.rows({1, 0}, Xr, yr, wr);
  EXPECT_EQ(Xr.row(0), X.row(1));
  EXPECT_DOUBLE_EQ(yr(1), t.mean(0));
  EXPECT_DOUBLE_EQ(wr(0), 1.0 / 1.5);
}

TEST(MergedReadings, LongConstantRunsStayExactAndBadSizesThrow)
{
  MergedReadings t(3);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Constant(30000, 3, 0.25);
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(30000, -93.0);
  t.add(X, y, Eigen::VectorXd());
  EXPECT_EQ(t.cells(), 1);
  EXPECT_EQ(t.count(0), 30000);
  EXPECT_DOUBLE_EQ(t.mean(0), -93.0);
  EXPECT_EQ(t.scatter(0), 0.0);
  EXPECT_DOUBLE_EQ(t.noiseScale(0), 1.0 / 30000);
  EXPECT_EQ(t.scaling().scale, 1.0);  // constant readings: scale 1
  EXPECT_THROW(t.add(Eigen::MatrixXd::Zero(2, 2), Eigen::VectorXd::Zero(2), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(t.add(Eigen::MatrixXd::Zero(2, 3), Eigen::VectorXd::Zero(3), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(MergedReadings(0), std::invalid_argument);

  // Many cells: storage grows, indices stay stable.
  MergedReadings g(1);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 999);
  Eigen::MatrixXd Xg(5000, 1);
  for (int i = 0; i < 5000; ++i)
    Xg(i, 0) = cell(rng);
  const std::vector<Eigen::Index> idx = g.add(Xg, Eigen::VectorXd::Zero(5000), Eigen::VectorXd());
  long total = 0;
  for (Eigen::Index k = 0; k < g.cells(); ++k)
    total += g.count(k);
  EXPECT_EQ(total, 5000);
  for (int i = 0; i < 5000; ++i)
    EXPECT_EQ(g.feature(idx[static_cast<std::size_t>(i)])(0), Xg(i, 0));
}
