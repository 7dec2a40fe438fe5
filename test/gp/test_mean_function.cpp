// SPDX-License-Identifier: BSD-3-Clause
// MeanFunction's defaults (random restart points, adaptToData), seen through a mean that keeps them.
#include <random>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/constant_mean.h"

using namespace active_jammer_localization::gp;

TEST(MeanFunction, DefaultStartPointsAreSeededAndInsideTheBox)
{
  const ConstantMean m(0.0, -2.0, 1.0);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Zero(4, 3);
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(4);
  std::mt19937 a(3), b(3);
  const std::vector<Eigen::VectorXd> sa = m.startPoints(X, y, 50, a), sb = m.startPoints(X, y, 50, b);
  ASSERT_EQ(sa.size(), 50u);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < sa.size(); ++i)
  {
    ASSERT_EQ(sa[i].size(), 1);
    EXPECT_EQ(sa[i], sb[i]);
    lo = std::min(lo, sa[i](0));
    hi = std::max(hi, sa[i](0));
  }
  EXPECT_GE(lo, -2.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, -1.5);  // spread over the box, not one point
  EXPECT_GT(hi, 0.5);
}

TEST(MeanFunction, DefaultAdaptToDataChangesNothing)
{
  ConstantMean m(0.5);
  m.adaptToData(Eigen::MatrixXd::Ones(3, 3), Eigen::VectorXd::Constant(3, -80.0));
  EXPECT_EQ(m.params()(0), 0.5);
  EXPECT_EQ(m.lowerBounds()(0), -3.0);
  EXPECT_EQ(m.upperBounds()(0), 3.0);
}
