// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/expected_improvement.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

TEST(ExpectedImprovement, MatchesClosedFormAndLimits)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  const double best = model.bestObserved();
  Eigen::VectorXd mean(3), var(3);
  mean << best + 1.0, best - 3.0, best + 2.0;
  var << 4.0, 1.0, 0.0;
  acquisition::ExpectedImprovement ei;
  EXPECT_EQ(ei.name(), "ei");
  const Eigen::VectorXd e = ei.evaluate(model, Q.topRows(3), mean, var);
  const double z = 0.5;  // (1 / 2)
  const double Phi = 0.5 * std::erfc(-z / std::sqrt(2.0)), phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
  EXPECT_NEAR(e(0), 1.0 * Phi + 2.0 * phi, 1e-12);
  EXPECT_GT(e(1), 0.0);
  EXPECT_LT(e(1), 0.01);
  EXPECT_NEAR(e(2), 2.0, 1e-12);  // sigma = 0: the plain improvement
}
