// SPDX-License-Identifier: BSD-3-Clause
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/exact_gp_surrogate.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

namespace
{
struct Data
{
  Eigen::MatrixXd X, Q;
  Eigen::VectorXd y, w;
};

Data makeData()
{
  std::mt19937 rng(17);
  Data d;
  d.X = ajl_gp_test::randomRows(31, 3, rng);
  d.y = ajl_gp_test::smoothField(d.X);
  d.w = Eigen::VectorXd::Ones(31);
  d.w.segment(20, 3).setConstant(10.0);
  d.Q = ajl_gp_test::randomRows(500, 3, rng);
  return d;
}

SurrogateParams warmEvery(int k)
{
  SurrogateParams p;
  p.refit.refit_every = k;
  p.refit.refit_cold = false;
  p.refit.warm_max_fit_iterations = 30;
  p.fit.seed = 5;
  p.capacity = 8;  // less than the data: the cache grows
  return p;
}
}  // namespace

TEST(ExactGpSurrogate, FollowsThePolicyExactlyLikeTheHandWrittenLoop)
{
  const Data d = makeData();
  const SurrogateParams p = warmEvery(2);
  ExactGpSurrogate s(GpRegressor(), d.Q, p);

  // The same loop by hand: cold fit on 21 readings, then batches of 2 (incremental, warm refit, incremental, ...).
  GpRegressor gp;
  std::mt19937 rng(p.fit.seed);
  PosteriorCache cache(d.Q, true, 8);
  FitParams cold = p.fit, warm = p.fit;
  cold.max_iterations = p.refit.max_fit_iterations;
  warm.max_iterations = p.refit.warm_max_fit_iterations;

  SurrogateUpdate u = s.update(d.X.topRows(21), d.y.head(21), d.w.head(21));
  EXPECT_TRUE(u.decision.refit && u.decision.cold);
  gp.fit(d.X.topRows(21), d.y.head(21), d.w.head(21));
  HyperparameterFitter(cold).fit(gp, p.refit.restarts, rng);
  cache.rebuild(gp);
  EXPECT_EQ(s.mean(), cache.mean());
  EXPECT_EQ(s.variance(), cache.variance());
  for (int b = 0; b < 5; ++b)
  {
    const int start = 21 + 2 * b, n = start + 2;
    u = s.update(d.X.middleRows(start, 2), d.y.segment(start, 2), d.w.segment(start, 2));
    const bool refit = b % 2 == 1;
    EXPECT_EQ(u.decision.refit, refit) << b;
    EXPECT_FALSE(u.decision.cold);
    EXPECT_FALSE(u.fit_failed);
    if (refit)
    {
      gp.fit(d.X.topRows(n), d.y.head(n), d.w.head(n));
      HyperparameterFitter(warm).fit(gp, p.refit.warm_restarts, rng);
      cache.rebuild(gp);
    }
    else
    {
      gp.addPoints(d.X.middleRows(start, 2), d.y.segment(start, 2), d.w.segment(start, 2));
      cache.append(gp);
    }
    EXPECT_EQ(s.model().hyperparameters(), gp.hyperparameters()) << b;
    EXPECT_EQ(s.mean(), cache.mean()) << b;
    EXPECT_EQ(s.variance(), cache.variance()) << b;
  }
  EXPECT_EQ(s.size(), 31);
  EXPECT_EQ(s.refitPolicy().updates(), 6);
  EXPECT_EQ(s.refitPolicy().refits(), 3);
  EXPECT_EQ(s.refitPolicy().failures(), 0);
  EXPECT_EQ(s.posterior().rebuilds(), 3);
  EXPECT_EQ(s.posterior().appends(), 3);

  // The posterior over the query set is the regressor's.
  Eigen::VectorXd mean, var;
  s.model().predict(d.Q, mean, var);
  EXPECT_LT((s.mean() - mean).cwiseAbs().maxCoeff(), 1e-4 * mean.cwiseAbs().maxCoeff());
  EXPECT_LT((s.variance() - var).cwiseAbs().maxCoeff(), 1e-3 * var.maxCoeff());
}

TEST(ExactGpSurrogate, ColdRefitsStartFromThePrototype)
{
  const Data d = makeData();
  SurrogateParams p;  // the paper's policy: a cold refit with 3 restarts on every update
  p.with_variance = false;
  p.fit.seed = 11;
  ExactGpSurrogate s(GpRegressor(), d.Q, p);
  s.update(d.X.topRows(21), d.y.head(21), Eigen::VectorXd());
  s.update(d.X.bottomRows(10), d.y.tail(10), Eigen::VectorXd());

  std::mt19937 rng(p.fit.seed);
  GpRegressor first;
  first.fit(d.X.topRows(21), d.y.head(21));
  HyperparameterFitter(p.fit).fit(first, 3, rng);
  GpRegressor fresh;  // not `first`: the second fit starts from the initial hyperparameters again
  fresh.fit(d.X, d.y);
  HyperparameterFitter(p.fit).fit(fresh, 3, rng);
  EXPECT_EQ(s.model().hyperparameters(), fresh.hyperparameters());
  EXPECT_EQ(s.refitPolicy().refits(), 2);
  EXPECT_EQ(s.variance().size(), 0);  // mean-only
  Eigen::VectorXd mean, var;
  fresh.predict(d.Q, mean, var);
  EXPECT_LT((s.mean() - mean).cwiseAbs().maxCoeff(), 1e-4 * mean.cwiseAbs().maxCoeff());
}

TEST(ExactGpSurrogate, TinyDataIsNoFailureAndBadInputThrowsWithoutCounting)
{
  const Data d = makeData();
  ExactGpSurrogate s(GpRegressor(), d.Q, SurrogateParams());
  EXPECT_EQ(s.mean().size(), 0);
  const SurrogateUpdate u = s.update(d.X.topRows(1), d.y.head(1), Eigen::VectorXd());
  EXPECT_TRUE(u.decision.refit);
  EXPECT_FALSE(u.fit_failed);  // one reading: nothing to optimise, not a failure
  EXPECT_EQ(s.refitPolicy().failures(), 0);
  EXPECT_TRUE(s.mean().allFinite());
  EXPECT_THROW(s.update(d.X.topRows(2), d.y.head(3), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(s.update(Eigen::MatrixXd::Zero(2, 2), d.y.head(2), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_EQ(s.refitPolicy().updates(), 1);
  EXPECT_FALSE(s.update(Eigen::MatrixXd(0, 3), Eigen::VectorXd(), Eigen::VectorXd()).decision.refit);
  EXPECT_EQ(s.refitPolicy().updates(), 1);  // an empty batch is no update
  EXPECT_THROW(ExactGpSurrogate(GpRegressor(), d.Q, warmEvery(0)), std::invalid_argument);
}
