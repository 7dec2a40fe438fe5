// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include "active_jammer_localization/planning/random_iid_strategy.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;

TEST(RandomIidStrategy, UniformOverF)
{
  std::mt19937 grid_rng(21);
  const auto g = ajl_test::makeRandomGrid(grid_rng, 9, 9, 0.3);
  const int n = static_cast<int>(g.feasible.size());
  ASSERT_GT(n, 20);
  RandomIidStrategy ris{StrategyParams()};
  std::mt19937 rng(2026);
  std::vector<int> counts(n, 0);
  const int calls = 500 * n;  // 1000 samples per cell (b_n = 2)
  const int agent = n / 2;
  for (int c = 0; c < calls; ++c)
  {
    const StrategyResult r = ris.next(g.feasible, agent, Eigen::VectorXd(), rng);
    ASSERT_EQ(r.waypoints.size(), 2u);
    EXPECT_EQ(r.agent, agent);  // no motion
    for (int k : r.waypoints)
    {
      ASSERT_GE(k, 0);
      ASSERT_LT(k, n);
      ++counts[k];
    }
  }
  // Pearson chi-square against the uniform distribution over F.
  const double expected = 2.0 * calls / n;
  double chi2 = 0.0;
  for (int c : counts)
    chi2 += (c - expected) * (c - expected) / expected;
  // Wilson-Hilferty 99.9 % quantile of chi-square with n-1 degrees of freedom.
  const double dof = n - 1;
  const double z = 3.090;
  const double crit = dof * std::pow(1.0 - 2.0 / (9.0 * dof) + z * std::sqrt(2.0 / (9.0 * dof)), 3);
  EXPECT_LT(chi2, crit) << "chi2 " << chi2 << " dof " << dof;
  // And not suspiciously perfect (a deterministic sweep would give ~0).
  EXPECT_GT(chi2, 0.2 * dof);
}

TEST(RandomIidStrategy, HonoursMeasurementOverride)
{
  const auto g = ajl_test::makeOpenGrid(5, 5);
  RandomIidStrategy ris{StrategyParams()};
  std::mt19937 rng(1);
  StrategyRequest r;
  r.measurements = 7;
  const StrategyResult out = ris.next(g.feasible, 3, Eigen::VectorXd(), rng, r);
  EXPECT_EQ(out.waypoints.size(), 7u);
  EXPECT_EQ(out.path, IndexPath{3});
  EXPECT_DOUBLE_EQ(out.length_m, 0.0);
}
