// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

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
