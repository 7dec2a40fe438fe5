// SPDX-License-Identifier: BSD-3-Clause
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/posterior_cache.h"

using namespace active_jammer_localization::gp;

namespace
{
Eigen::MatrixXd randomRows(int n, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd X(n, 3);
  for (int i = 0; i < n; ++i)
    X.row(i) << u(rng), u(rng), 0.2 * u(rng);
  return X;
}

Eigen::VectorXd field(const Eigen::MatrixXd& X, std::mt19937& rng)
{
  std::normal_distribution<double> noise(0.0, 1.5);
  Eigen::VectorXd y(X.rows());
  for (int i = 0; i < X.rows(); ++i)
  {
    const double d = std::hypot(X(i, 0) - 0.3, X(i, 1) - 0.6) * 300.0;
    y[i] = -40.0 - 25.0 * std::log10(std::max(d, 1.0)) + 5.0 * std::sin(9.0 * X(i, 0)) + noise(rng);
  }
  return y;
}

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}
}  // namespace

TEST(PosteriorCache, RebuildMatchesRegressorPredict)
{
  std::mt19937 rng(3);
  const Eigen::MatrixXd X = randomRows(30, rng);
  const Eigen::VectorXd y = field(X, rng);
  const Eigen::MatrixXd Q = randomRows(400, rng);
  GpRegressor gp;
  gp.fit(X, y);
  HyperparameterFitter().fit(gp);
  Eigen::VectorXd mu, var;
  gp.predict(Q, mu, var);

  PosteriorCache cache(Q, true, 10);
  cache.rebuild(gp);
  EXPECT_EQ(cache.size(), 30);
  EXPECT_LT(relErr(cache.mean(), mu), 1e-4);
  EXPECT_LT((cache.variance() - var).cwiseAbs().maxCoeff(), 1e-3 * var.maxCoeff());
  EXPECT_GE(cache.variance().minCoeff(), 0.0);

  PosteriorCache mean_only(Q, false, 10);
  mean_only.rebuild(gp);
  EXPECT_LT(relErr(mean_only.mean(), mu), 1e-4);
  EXPECT_EQ(mean_only.variance().size(), 0);
}

TEST(PosteriorCache, RankBUpdatesEqualAFullRebuild)
{
  std::mt19937 rng(5);
  const Eigen::MatrixXd X = randomRows(40, rng);
  const Eigen::VectorXd y = field(X, rng);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(40);
  w.tail(5).setConstant(10.0);  // floor-like readings with more noise
  const Eigen::MatrixXd Q = randomRows(300, rng);

  GpRegressor gp;
  gp.fit(X.topRows(20), y.head(20), w.head(20));
  PosteriorCache inc(Q, true, 8);  // small capacity: growth is exercised too
  PosteriorCache inc_mean(Q, false, 8);
  inc.rebuild(gp);
  inc_mean.rebuild(gp);
  for (int i = 20; i < 40; i += 2)
  {
    gp.addPoints(X.middleRows(i, 2), y.segment(i, 2), w.segment(i, 2));
    inc.append(gp);
    inc_mean.append(gp);
  }
  inc.append(gp);  // nothing new: no change
  ASSERT_EQ(inc.size(), 40);
  EXPECT_EQ(inc.rebuilds(), 1);
  EXPECT_EQ(inc.appends(), 10);
  Eigen::VectorXd mu, var;
  gp.predict(Q, mu, var);  // same hyperparameters and scaling as the incremental path
  EXPECT_LT(relErr(inc.mean(), mu), 1e-4);
  EXPECT_LT(relErr(inc_mean.mean(), mu), 1e-4);
  EXPECT_LT((inc.variance() - var).cwiseAbs().maxCoeff(), 1e-3 * var.maxCoeff());

  PosteriorCache full(Q, true, 40);
  full.rebuild(gp);
  EXPECT_LT(relErr(inc.mean(), full.mean()), 1e-5);
  EXPECT_LT((inc.variance() - full.variance()).cwiseAbs().maxCoeff(), 1e-4 * var.maxCoeff());
}

TEST(PosteriorCache, WithoutDataGivesThePrior)
{
  std::mt19937 rng(1);
  const Eigen::MatrixXd Q = randomRows(50, rng);
  GpRegressor gp;
  PosteriorCache cache(Q, true, 4);
  EXPECT_EQ(cache.mean().size(), 0);  // nothing before the first rebuild
  cache.rebuild(gp);
  Eigen::VectorXd mu, var;
  gp.predict(Q, mu, var);
  EXPECT_EQ(cache.mean().size(), 50);
  EXPECT_LT((cache.mean() - mu).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((cache.variance() - var).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(cache.variance().minCoeff(), 0.0);
}

TEST(PosteriorCache, AppendAfterARefitOrWrongQueryIsAnError)
{
  std::mt19937 rng(9);
  const Eigen::MatrixXd X = randomRows(12, rng);
  const Eigen::VectorXd y = field(X, rng);
  GpRegressor gp;
  gp.fit(X.topRows(10), y.head(10));
  PosteriorCache cache(randomRows(20, rng), true, 16);
  cache.rebuild(gp);
  gp.setHyperparameters(gp.hyperparameters() * 1.01);
  gp.addPoints(X.bottomRows(2), y.tail(2));
  EXPECT_THROW(cache.append(gp), std::logic_error);  // new hyperparameters: only rebuild() is valid
  cache.rebuild(gp);
  EXPECT_EQ(cache.size(), 12);
  gp.fit(X.topRows(10), y.head(10));  // new scaling and fewer readings
  EXPECT_THROW(cache.append(gp), std::logic_error);
  EXPECT_THROW(PosteriorCache(Eigen::MatrixXd::Zero(2, 2), true, 4).rebuild(gp), std::invalid_argument);
}

TEST(PosteriorCache, VarianceAfterHallucinatedReadingsEqualsTheVarianceAfterRealOnes)
{
  std::mt19937 rng(9);
  const Eigen::MatrixXd X = randomRows(25, rng);
  const Eigen::VectorXd y = field(X, rng);
  const Eigen::MatrixXd Q = randomRows(200, rng);
  GpRegressor gp;
  gp.fit(X, y);
  HyperparameterFitter().fit(gp);
  PosteriorCache cache(Q, true, 40);
  cache.rebuild(gp);
  const std::vector<int> at{17, 150, 17};  // a repeated row = two readings there
  const Eigen::VectorXd after = cache.varianceAfter(gp, at);

  // The same readings for real (values do not matter for the variance): the variance must match.
  Eigen::MatrixXd Xa(3, 3);
  Eigen::VectorXd ya(3);
  for (int j = 0; j < 3; ++j)
  {
    Xa.row(j) = Q.row(at[j]);
    ya[j] = cache.mean()[at[j]];
  }
  GpRegressor real = gp;
  real.addPoints(Xa, ya);
  PosteriorCache appended = cache;
  appended.append(real);
  EXPECT_LT((after - appended.variance()).cwiseAbs().maxCoeff(), 1e-3 * cache.variance().maxCoeff());
  EXPECT_LT(after[17], 0.8 * cache.variance()[17]);
  EXPECT_TRUE(((after.array() - cache.variance().array()) <= 1e-9).all());  // never larger
  EXPECT_EQ(cache.varianceAfter(gp, {}), cache.variance());

  EXPECT_THROW(cache.varianceAfter(gp, {200}), std::out_of_range);
  PosteriorCache mean_only(Q, false, 10);
  mean_only.rebuild(gp);
  EXPECT_THROW(mean_only.varianceAfter(gp, {0}), std::logic_error);
}
