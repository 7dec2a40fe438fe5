// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>

#include "active_jammer_localization/acquisition/normalization.h"

using namespace active_jammer_localization::acquisition;

TEST(NormalizeMinMax, MapsToUnitInterval)
{
  Eigen::VectorXd v(4);
  v << -3.0, 1.0, 5.0, 0.0;
  const Eigen::VectorXd n = normalizeMinMax(v);
  EXPECT_DOUBLE_EQ(n(0), 0.0);
  EXPECT_DOUBLE_EQ(n(1), 0.5);
  EXPECT_DOUBLE_EQ(n(2), 1.0);
  EXPECT_DOUBLE_EQ(n(3), 3.0 / 8.0);
}

TEST(NormalizeMinMax, ConstantMapIsNeutralAndNonFiniteIsZero)
{
  EXPECT_TRUE(normalizeMinMax(Eigen::VectorXd::Constant(5, -42.0)).isApprox(Eigen::VectorXd::Constant(5, 0.5)));
  Eigen::VectorXd v(4);
  v << 1.0, std::numeric_limits<double>::quiet_NaN(), 3.0, -std::numeric_limits<double>::infinity();
  const Eigen::VectorXd n = normalizeMinMax(v);
  EXPECT_EQ(n(1), 0.0);
  EXPECT_EQ(n(3), 0.0);
  EXPECT_EQ(n(2), 1.0);
  EXPECT_EQ(normalizeMinMax(Eigen::VectorXd()).size(), 0);
  Eigen::VectorXd all_nan = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(normalizeMinMax(all_nan).isZero());
}

TEST(Argmax, IgnoresNonFiniteAndTakesFirstOnTies)
{
  Eigen::VectorXd v(5);
  v << 1.0, std::numeric_limits<double>::quiet_NaN(), 4.0, 4.0, std::numeric_limits<double>::infinity();
  EXPECT_EQ(argmax(v), 2);
  EXPECT_EQ(argmax(Eigen::VectorXd()), -1);
  EXPECT_EQ(argmax(Eigen::VectorXd::Constant(3, std::numeric_limits<double>::quiet_NaN())), -1);
}
