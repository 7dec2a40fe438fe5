// SPDX-License-Identifier: BSD-3-Clause
#include <stdexcept>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/thompson_sampling.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

TEST(ThompsonSampling, SeededDrawsAreReproducibleAndVary)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  acquisition::ThompsonSampling a(7), b(7);
  EXPECT_EQ(a.name(), "thompson");
  const Eigen::VectorXd s1 = a.evaluate(model, Q, mean, var);
  const Eigen::VectorXd s2 = b.evaluate(model, Q, mean, var);
  EXPECT_EQ(s1, s2);
  const Eigen::VectorXd s3 = a.evaluate(model, Q, mean, var);
  EXPECT_GT((s3 - s1).cwiseAbs().maxCoeff(), 1e-6);
  // A draw stays within a few posterior standard deviations of the mean.
  EXPECT_LT(((s1 - mean).array().abs() / (var.array().sqrt() + 0.5)).maxCoeff(), 6.0);
  EXPECT_THROW(acquisition::ThompsonSampling(1, 0), std::invalid_argument);
  EXPECT_THROW(a.evaluate(model, Q, mean.head(2), var), std::invalid_argument);
}
