// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

TEST(TwoScaleSeKernel, IsTheSumOfItsComponents)
{
  TwoScaleSeKernel k;
  std::mt19937 rng(3);
  const Eigen::MatrixXd A = ajl_gp_test::randomRows(7, 3, rng), B = ajl_gp_test::randomRows(5, 3, rng);
  const Eigen::MatrixXd sum = k.longComponent().cross(A, B) + k.shortComponent().cross(A, B);
  EXPECT_LT((k.cross(A, B) - sum).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(k.numParams(), 8);
  EXPECT_EQ(k.paramNames().size(), 8u);
}

TEST(TwoScaleSeKernel, ShortBoxStaysBelowLongBox)
{
  TwoScaleSeKernel k;
  const Eigen::VectorXd lo = k.lowerBounds(), hi = k.upperBounds();
  for (int d = 0; d < 3; ++d)
  {
    EXPECT_LE(hi(5 + d), lo(1 + d));  // max log short lengthscale <= min log long lengthscale
  }
  TwoScaleSeKernel::Params bad;
  bad.short_bounds.lengthscale_max_all = 0.5;  // overlaps the long box [0.1, 10]
  EXPECT_THROW(TwoScaleSeKernel{bad}, std::invalid_argument);
}
