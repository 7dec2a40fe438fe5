// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/constant_mean.h"

using namespace active_jammer_localization::gp;

TEST(ConstantMean, ValueAndGradient)
{
  ConstantMean m(0.3);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Constant(4, 3, -0.2);
  EXPECT_TRUE(m.value(X, TargetScaling()).isApprox(Eigen::VectorXd::Constant(4, 0.3)));
  EXPECT_TRUE(m.gradient(X, TargetScaling()).isOnes());
  EXPECT_EQ(m.gradient(X, TargetScaling()).cols(), 1);
  m.setParams(Eigen::VectorXd::Constant(1, -1.25));
  EXPECT_EQ(m.params()(0), -1.25);
  const auto copy = m.clone();
  EXPECT_EQ(copy->params()(0), -1.25);
  EXPECT_EQ(copy->name(), "constant");
  EXPECT_EQ(m.paramNames(), std::vector<std::string>{"c"});
}

TEST(ConstantMean, RejectsBadValues)
{
  EXPECT_THROW(ConstantMean(5.0), std::invalid_argument);  // outside the default box [-3, 3]
  EXPECT_THROW(ConstantMean(0.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(ConstantMean(0.0, -std::numeric_limits<double>::infinity(), 1.0), std::invalid_argument);
  ConstantMean m;
  EXPECT_THROW(m.setParams(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(m.setParams(Eigen::VectorXd::Constant(1, std::numeric_limits<double>::quiet_NaN())), std::invalid_argument);
  const ConstantMean boxed(0.0, -0.5, 2.0);
  EXPECT_EQ(boxed.lowerBounds()(0), -0.5);
  EXPECT_EQ(boxed.upperBounds()(0), 2.0);
}
