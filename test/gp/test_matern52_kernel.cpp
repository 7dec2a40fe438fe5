// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/matern52_kernel.h"

using namespace active_jammer_localization::gp;

TEST(Matern52Kernel, ClosedFormValue)
{
  Matern52Kernel k(1, 1.5, 0.4);
  Eigen::MatrixXd a(1, 1), b(1, 1);
  a << 0.1;
  b << 0.5;
  const double r = 1.0, s5 = std::sqrt(5.0);
  EXPECT_NEAR(k.cross(a, b)(0, 0), 1.5 * (1 + s5 * r + 5.0 / 3.0 * r * r) * std::exp(-s5 * r), 1e-14);
}
