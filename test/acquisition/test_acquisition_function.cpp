// SPDX-License-Identifier: BSD-3-Clause
// UCB, EI, PI and Thompson sampling maps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "active_jammer_localization/acquisition/acquisition_function.h"
#include "active_jammer_localization/acquisition/normalization.h"
#include "active_jammer_localization/gp/se_ard_kernel.h"

using namespace active_jammer_localization;

namespace
{
gp::GpRegressor fittedGp(Eigen::MatrixXd& query)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd X(20, 3);
  Eigen::VectorXd y(20);
  for (int i = 0; i < 20; ++i)
  {
    X.row(i) << u(rng), u(rng), 0.0;
    y(i) = -60.0 - 20.0 * (X.row(i).head<2>() - Eigen::RowVector2d(0.3, 0.7)).norm();
  }
  gp::GpRegressor model(std::make_unique<gp::SeArdKernel>(3, 1.0, 0.3));
  model.fit(X, y);
  query.resize(400, 3);
  for (int i = 0; i < 400; ++i)
  {
    query.row(i) << (i % 20 + 0.5) / 20.0, (i / 20 + 0.5) / 20.0, 0.0;
  }
  return model;
}
}  // namespace

TEST(UcbAcquisition, IsMeanPlusKappaSigma)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  acquisition::UcbAcquisition ucb;  // kappa = 2 by default
  EXPECT_EQ(ucb.kappa(), 2.0);
  const Eigen::VectorXd a = ucb.evaluate(model, Q, mean, var);
  ASSERT_EQ(a.size(), Q.rows());
  for (Eigen::Index i = 0; i < a.size(); i += 37)
  {
    EXPECT_NEAR(a(i), mean(i) + 2.0 * std::sqrt(var(i)), 1e-12);
  }
  EXPECT_TRUE(ucb.evaluate(model, Q).isApprox(a));
  EXPECT_THROW(acquisition::UcbAcquisition(-1.0), std::invalid_argument);
  EXPECT_THROW(ucb.evaluate(model, Q, mean.head(3), var), std::invalid_argument);
}

TEST(ExpectedImprovement, MatchesClosedFormAndLimits)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  const double best = model.bestObserved();
  Eigen::VectorXd mean(3), var(3);
  mean << best + 1.0, best - 3.0, best + 2.0;
  var << 4.0, 1.0, 0.0;
  acquisition::ExpectedImprovement ei;
  acquisition::ProbabilityOfImprovement pi;
  const Eigen::VectorXd e = ei.evaluate(model, Q.topRows(3), mean, var);
  const Eigen::VectorXd p = pi.evaluate(model, Q.topRows(3), mean, var);
  const double z = 0.5;  // (1 / 2)
  const double Phi = 0.5 * std::erfc(-z / std::sqrt(2.0)), phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
  EXPECT_NEAR(e(0), 1.0 * Phi + 2.0 * phi, 1e-12);
  EXPECT_NEAR(p(0), Phi, 1e-12);
  EXPECT_GT(e(1), 0.0);
  EXPECT_LT(e(1), 0.01);
  EXPECT_NEAR(e(2), 2.0, 1e-12);  // sigma = 0: the plain improvement
  EXPECT_EQ(p(2), 1.0);
}

TEST(ThompsonSampling, SeededDrawsAreReproducibleAndVary)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  acquisition::ThompsonSampling a(7), b(7);
  const Eigen::VectorXd s1 = a.evaluate(model, Q, mean, var);
  const Eigen::VectorXd s2 = b.evaluate(model, Q, mean, var);
  EXPECT_EQ(s1, s2);
  const Eigen::VectorXd s3 = a.evaluate(model, Q, mean, var);
  EXPECT_GT((s3 - s1).cwiseAbs().maxCoeff(), 1e-6);
  // A draw stays within a few posterior standard deviations of the mean.
  EXPECT_LT(((s1 - mean).array().abs() / (var.array().sqrt() + 0.5)).maxCoeff(), 6.0);
}

TEST(MakeAcquisition, ByName)
{
  EXPECT_EQ(acquisition::makeAcquisition("ucb", 1.5)->name(), "ucb");
  EXPECT_EQ(acquisition::makeAcquisition("ei")->name(), "ei");
  EXPECT_EQ(acquisition::makeAcquisition("pi")->name(), "pi");
  EXPECT_EQ(acquisition::makeAcquisition("thompson", 2.0, 3)->name(), "thompson");
  EXPECT_THROW(acquisition::makeAcquisition("bogus"), std::invalid_argument);
}

TEST(Acquisition, UcbArgmaxIsNearTheSourceOnceExploited)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  acquisition::UcbAcquisition greedy(0.0);
  const Eigen::Index k = acquisition::argmax(greedy.evaluate(model, Q));
  ASSERT_GE(k, 0);
  EXPECT_LT((Q.row(k).head<2>() - Eigen::RowVector2d(0.3, 0.7)).norm(), 0.15);
}
