// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/se_ard_kernel.h"

using namespace active_jammer_localization::gp;

TEST(SeArdKernel, ClosedFormValue)
{
  SeArdKernel k(2, 2.0, 0.5);
  Eigen::VectorXd p = k.logParams();
  p(2) = std::log(2.0);  // second lengthscale 2
  k.setLogParams(p);
  Eigen::MatrixXd a(1, 2), b(1, 2);
  a << 0.0, 0.0;
  b << 0.5, 1.0;
  // 2 exp(-0.5 (0.25/0.25 + 1/4))
  EXPECT_NEAR(k.cross(a, b)(0, 0), 2.0 * std::exp(-0.5 * 1.25), 1e-14);
  EXPECT_NEAR(k.diag(a)(0), 2.0, 0.0);
}
