// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/probability_of_improvement.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

TEST(ProbabilityOfImprovement, MatchesClosedFormAndLimits)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  const double best = model.bestObserved();
  Eigen::VectorXd mean(4), var(4);
  mean << best + 1.0, best - 3.0, best + 2.0, best - 1.0;
  var << 4.0, 1.0, 0.0, 0.0;
  acquisition::ProbabilityOfImprovement pi;
  EXPECT_EQ(pi.name(), "pi");
  const Eigen::VectorXd p = pi.evaluate(model, Q.topRows(4), mean, var);
  EXPECT_NEAR(p(0), 0.5 * std::erfc(-0.5 / std::sqrt(2.0)), 1e-12);  // Phi(1 / 2)
  EXPECT_NEAR(p(1), 0.5 * std::erfc(3.0 / std::sqrt(2.0)), 1e-12);   // Phi(-3)
  EXPECT_EQ(p(2), 1.0);  // sigma = 0 above the incumbent
  EXPECT_EQ(p(3), 0.0);  // sigma = 0 below it
}
