// SPDX-License-Identifier: BSD-3-Clause
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/refit_policy.h"

using namespace active_jammer_localization::gp;

TEST(RefitPolicy, PaperDefaultRefitsColdOnEveryUpdate)
{
  RefitPolicy policy;
  for (int u = 0; u < 4; ++u)
  {
    const RefitDecision d = policy.next(35 + 2 * u);
    EXPECT_TRUE(d.refit);
    EXPECT_TRUE(d.cold);
    EXPECT_EQ(d.restarts, 3);
    EXPECT_EQ(d.max_iterations, 100);
  }
  EXPECT_EQ(policy.updates(), 4);
  EXPECT_EQ(policy.refits(), 4);
}

TEST(RefitPolicy, EveryKthUpdateWarmAfterTheFirstColdOne)
{
  RefitParams p;
  p.refit_every = 3;
  p.refit_cold = false;
  p.restarts = 4;
  p.warm_restarts = 1;
  p.max_fit_iterations = 90;
  p.warm_max_fit_iterations = 20;
  RefitPolicy policy(p);
  std::string schedule;
  for (int u = 0; u < 8; ++u)
  {
    const RefitDecision d = policy.next(10 + u);
    schedule += d.refit ? (d.cold ? 'C' : 'W') : '.';
    if (d.refit && d.cold)
    {
      EXPECT_EQ(d.restarts, 4);
      EXPECT_EQ(d.max_iterations, 90);
    }
    else if (d.refit)
    {
      EXPECT_EQ(d.restarts, 1);
      EXPECT_EQ(d.max_iterations, 20);
    }
  }
  EXPECT_EQ(schedule, "C..W..W.");
  EXPECT_EQ(policy.refits(), 3);
}

TEST(RefitPolicy, DataGrowthTriggersARefitBeforeTheUpdateCount)
{
  RefitParams p;
  p.refit_every = 100;
  p.refit_growth = 0.5;  // 20 readings at the cold fit: the next refit once n >= 30
  RefitPolicy policy(p);
  EXPECT_TRUE(policy.next(20).refit);
  std::string schedule;
  for (long n = 22; n <= 50; n += 2)
    schedule += policy.next(n).refit ? 'R' : '.';
  // Refits at n = 30 and then at n >= 45: n = 46.
  EXPECT_EQ(schedule, "....R.......R..");
  EXPECT_EQ(policy.refits(), 3);
}

TEST(RefitPolicy, CountsFailuresAndRejectsBadSettings)
{
  RefitPolicy policy;
  policy.next(5);
  policy.countFailure();
  EXPECT_EQ(policy.failures(), 1);
  RefitParams bad;
  bad.refit_every = 0;
  try
  {
    RefitPolicy{bad};
    FAIL() << "refit_every = 0 accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("refit_every"), std::string::npos) << e.what();
  }
  bad = RefitParams();
  bad.refit_growth = -0.1;
  EXPECT_THROW(RefitPolicy::validate(bad), std::invalid_argument);
  bad = RefitParams();
  bad.warm_restarts = -1;
  EXPECT_THROW(RefitPolicy::validate(bad), std::invalid_argument);
  bad = RefitParams();
  bad.warm_max_fit_iterations = 0;
  EXPECT_THROW(RefitPolicy::validate(bad), std::invalid_argument);
}
