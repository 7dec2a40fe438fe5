// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>

#include "active_jammer_localization/gp/sequential_gp.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

TEST(SequentialGp, RefitsEveryKAndUpdatesIncrementallyInBetween)
{
  std::mt19937 rng(5);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(51, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  FitParams fp;
  fp.refit_every = 3;
  fp.min_lml_gain = -std::numeric_limits<double>::infinity();  // always adopt the refit
  SequentialGp seq(GpRegressor(), fp);
  EXPECT_TRUE(seq.initialize(X.topRows(35), y.head(35)).optimized);
  int refits = 0;
  for (int it = 0; it < 8; ++it)
  {
    const Eigen::VectorXd before = seq.model().hyperparameters();
    const FitResult r = seq.add(X.middleRows(35 + 2 * it, 2), y.segment(35 + 2 * it, 2));
    const bool expect_refit = (it + 1) % 3 == 0;
    EXPECT_EQ(r.optimized, expect_refit) << "update " << it + 1;
    refits += r.optimized ? 1 : 0;
    if (!expect_refit)
    {
      EXPECT_EQ(seq.model().hyperparameters(), before);
    }
    EXPECT_EQ(seq.model().size(), 37 + 2 * it);
  }
  EXPECT_EQ(refits, 2);
  EXPECT_EQ(seq.refits(), 3);  // initial + 2
  // Incremental state equals a full factorisation.
  GpRegressor full(seq.model());
  full.refactorize();
  EXPECT_NEAR(full.logMarginalLikelihood(), seq.model().logMarginalLikelihood(), 1e-8);
}

TEST(SequentialGp, KeepsTheIncrementalModelWhenARefitGainsTooLittle)
{
  std::mt19937 rng(6);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(45, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  FitParams fp;
  fp.refit_every = 1;
  fp.min_lml_gain = std::numeric_limits<double>::infinity();  // never adopt
  SequentialGp seq(GpRegressor(), fp);
  seq.initialize(X.topRows(35), y.head(35));
  const Eigen::VectorXd h = seq.model().hyperparameters();
  const std::uint64_t version = seq.model().factorVersion();
  for (int it = 0; it < 5; ++it)
  {
    EXPECT_TRUE(seq.add(X.middleRows(35 + 2 * it, 2), y.segment(35 + 2 * it, 2)).optimized);
  }
  EXPECT_EQ(seq.model().size(), 45);
  EXPECT_EQ(seq.model().hyperparameters(), h);
  EXPECT_EQ(seq.model().factorVersion(), version);  // only incremental updates reached the model
  EXPECT_EQ(seq.adoptedRefits(), 0);
  EXPECT_EQ(seq.refits(), 6);
}
