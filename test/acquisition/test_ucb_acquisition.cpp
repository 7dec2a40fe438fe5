// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/ucb_acquisition.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

TEST(UcbAcquisition, IsMeanPlusKappaSigma)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  acquisition::UcbAcquisition ucb;  // kappa = 2 by default
  EXPECT_EQ(ucb.kappa(), 2.0);
  EXPECT_EQ(ucb.name(), "ucb");
  const Eigen::VectorXd a = ucb.evaluate(model, Q, mean, var);
  ASSERT_EQ(a.size(), Q.rows());
  for (Eigen::Index i = 0; i < a.size(); i += 37)
  {
    EXPECT_NEAR(a(i), mean(i) + 2.0 * std::sqrt(var(i)), 1e-12);
  }
  EXPECT_TRUE(ucb.evaluate(model, Q).isApprox(a));  // the convenience overload predicts first
  EXPECT_THROW(acquisition::UcbAcquisition(-1.0), std::invalid_argument);
  EXPECT_THROW(acquisition::UcbAcquisition{std::numeric_limits<double>::infinity()}, std::invalid_argument);
  EXPECT_THROW(ucb.evaluate(model, Q, mean.head(3), var), std::invalid_argument);
}

TEST(UcbAcquisition, GreedyArgmaxIsNearTheSource)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  acquisition::UcbAcquisition greedy(0.0);
  Eigen::Index k = -1;
  greedy.evaluate(model, Q).maxCoeff(&k);
  ASSERT_GE(k, 0);
  EXPECT_LT((Q.row(k).head<2>() - Eigen::RowVector2d(0.3, 0.7)).norm(), 0.15);
}
