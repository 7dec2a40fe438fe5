// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/posterior_cache.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

TEST(PosteriorCache, IncrementalAndFullUpdatesMatchPredict)
{
  std::mt19937 rng(21);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(50, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  const Eigen::MatrixXd Q = ajl_gp_test::randomRows(3000, 3, rng);
  GpRegressor model;
  PosteriorCache cache(Q);
  EXPECT_FALSE(cache.update(model));  // no data: the prior
  Eigen::VectorXd mean, var;
  auto check = [&](const char* what) {
    model.predict(Q, mean, var);
    EXPECT_LT((cache.mean() - mean).cwiseAbs().maxCoeff(), 1e-8) << what;
    EXPECT_LT((cache.variance() - var).cwiseAbs().maxCoeff(), 1e-8) << what;
  };
  check("prior");
  model.fit(X.topRows(30), y.head(30));
  HyperparameterFitter().fit(model);
  EXPECT_FALSE(cache.update(model));
  check("after fit");
  for (int b = 0; b < 10; ++b)
  {
    model.addPoints(X.middleRows(30 + 2 * b, 2), y.segment(30 + 2 * b, 2));
    EXPECT_TRUE(cache.update(model));
    check("after addPoints");
  }
  EXPECT_TRUE(cache.update(model));  // nothing new: still incremental, unchanged
  model.setHyperparameters(model.hyperparameters() * 1.01);
  EXPECT_FALSE(cache.update(model));
  check("after new hyperparameters");
  EXPECT_EQ(cache.fullUpdates(), 3);
  EXPECT_THROW(PosteriorCache(Eigen::MatrixXd::Zero(2, 2)).update(model), std::invalid_argument);
}
