// SPDX-License-Identifier: BSD-3-Clause
#include <limits>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/mean_argmax.h"

using active_jammer_localization::localization::meanArgmax;

TEST(MeanArgmax, SkipsNonFiniteAndTakesTheFirstOnTies)
{
  Eigen::VectorXd m(5);
  m << -80.0, -50.0, std::numeric_limits<double>::quiet_NaN(), -51.0, -50.0;
  EXPECT_EQ(meanArgmax(m), 1);
  EXPECT_EQ(meanArgmax(Eigen::VectorXd()), -1);
  EXPECT_EQ(meanArgmax(Eigen::VectorXd::Constant(3, std::numeric_limits<double>::quiet_NaN())), -1);
}
