// SPDX-License-Identifier: BSD-3-Clause
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/zero_mean.h"

using namespace active_jammer_localization::gp;

TEST(ZeroMean, IsZeroWithoutParameters)
{
  const ZeroMean m;
  TargetScaling s;
  s.offset = -70.0;
  s.scale = 8.0;
  const Eigen::MatrixXd X = Eigen::MatrixXd::Constant(5, 3, 0.4);
  EXPECT_TRUE(m.value(X, s).isZero());
  EXPECT_EQ(m.value(X, s).size(), 5);
  EXPECT_EQ(m.gradient(X, s).rows(), 5);
  EXPECT_EQ(m.gradient(X, s).cols(), 0);
  EXPECT_EQ(m.numParams(), 0);
  EXPECT_TRUE(m.paramNames().empty());
  EXPECT_EQ(m.clone()->name(), "zero");
}

TEST(ZeroMean, RejectsParameters)
{
  ZeroMean m;
  EXPECT_NO_THROW(m.setParams(Eigen::VectorXd()));
  EXPECT_THROW(m.setParams(Eigen::VectorXd::Zero(1)), std::invalid_argument);
}
