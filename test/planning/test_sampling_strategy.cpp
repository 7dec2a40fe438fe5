// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "active_jammer_localization/planning/sampling_strategy.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;

TEST(SamplingStrategy, FactoryKnowsTheFourNames)
{
  for (const std::string& name : samplingStrategyNames())
  {
    const SamplingStrategyPtr s = makeSamplingStrategy(name);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->name(), name);
  }
  EXPECT_TRUE(std::isinf(makeSamplingStrategy("aucb_inf")->params().budget_steps));
  EXPECT_DOUBLE_EQ(makeSamplingStrategy("aucb")->params().budget_steps, 50.0);
  try
  {
    makeSamplingStrategy("a-ucb");
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("a-ucb"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("aucb_inf"), std::string::npos);
  }
}

TEST(SamplingStrategy, RejectsBadParamsAndInputs)
{
  StrategyParams p;
  p.measurements = 0;
  EXPECT_THROW(makeSamplingStrategy("ris", p), std::invalid_argument);
  p = StrategyParams();
  p.lambda_info = p.lambda_len;
  EXPECT_THROW(makeSamplingStrategy("aucb", p), std::invalid_argument);
  p = StrategyParams();
  p.budget_steps = kInfiniteBudget;
  EXPECT_THROW(makeSamplingStrategy("rm", p), std::invalid_argument);
  p.connectivity = 6;
  EXPECT_THROW(makeSamplingStrategy("aucb", p), std::invalid_argument);

  const auto g = ajl_test::makeOpenGrid(6, 6);
  std::mt19937 rng(1);
  auto s = makeSamplingStrategy("aucb");
  EXPECT_THROW(s->next(g.feasible, 36, g.acquisition, rng), std::invalid_argument);
  EXPECT_THROW(s->next(g.feasible, 0, Eigen::VectorXd::Zero(5), rng), std::invalid_argument);
  Eigen::VectorXd nan_map = g.acquisition;
  nan_map[3] = std::nan("");
  EXPECT_THROW(s->next(g.feasible, 0, nan_map, rng), std::invalid_argument);
  StrategyRequest r;
  r.measurements = 0;
  EXPECT_THROW(s->next(g.feasible, 0, g.acquisition, rng, r), std::invalid_argument);
  // rm and ris do not need a map.
  EXPECT_NO_THROW(makeSamplingStrategy("rm")->next(g.feasible, 0, Eigen::VectorXd(), rng));
  EXPECT_NO_THROW(makeSamplingStrategy("ris")->next(g.feasible, 0, Eigen::VectorXd(), rng));
}
