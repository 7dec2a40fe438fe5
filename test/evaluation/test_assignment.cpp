// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/assignment.h"

using active_jammer_localization::evaluation::optimalAssignment;

namespace
{
double totalCost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] >= 0)
      sum += cost(static_cast<Eigen::Index>(i), assignment[i]);
  return sum;
}

/** The least total cost over every one-to-one assignment of min(r, c) pairs (brute force over permutations). */
double bruteForce(const Eigen::MatrixXd& cost)
{
  const bool wide = cost.rows() <= cost.cols();
  const Eigen::MatrixXd m = wide ? cost : Eigen::MatrixXd(cost.transpose());
  std::vector<int> cols(static_cast<std::size_t>(m.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do  // every ordering of the columns; the first m.rows() of them are the rows' partners
  {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      sum += m(i, cols[static_cast<std::size_t>(i)]);
    best = std::min(best, sum);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return m.rows() == 0 ? 0.0 : best;
}

void expectValid(const Eigen::MatrixXd& cost, const std::vector<int>& a)
{
  ASSERT_EQ(a.size(), static_cast<std::size_t>(cost.rows()));
  std::set<int> used;
  int assigned = 0;
  for (int j : a)
  {
    if (j < 0)
      continue;
    EXPECT_LT(j, cost.cols());
    EXPECT_TRUE(used.insert(j).second) << "column " << j << " used twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(cost.rows(), cost.cols()));
}
}  // namespace

TEST(Assignment, HandComputedSquareCase)
{
  // Row by row the cheapest column gives 1 + 4 + 9 = 14; the optimum is 3 + 4 + 3 = 10 (columns 2, 1, 0).
  Eigen::MatrixXd c(3, 3);
  c << 1, 2, 3,
       2, 4, 6,
       3, 6, 9;
  const std::vector<int> a = optimalAssignment(c);
  EXPECT_EQ(a, (std::vector<int>{2, 1, 0}));
  EXPECT_DOUBLE_EQ(totalCost(c, a), 10.0);
  EXPECT_DOUBLE_EQ(bruteForce(c), 10.0);
}

TEST(Assignment, RectangularInBothDirections)
{
  Eigen::MatrixXd wide(2, 3);
  wide << 5, 1, 4,
          2, 1, 8;
  const std::vector<int> a = optimalAssignment(wide);
  EXPECT_EQ(a, (std::vector<int>{1, 0}));  // 1 + 2 = 3 (not 1 + ... with column 1 twice)
  const Eigen::MatrixXd tall = wide.transpose();
  const std::vector<int> b = optimalAssignment(tall);
  EXPECT_EQ(b, (std::vector<int>{1, 0, -1}));  // the third row is left over
  EXPECT_TRUE(optimalAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(optimalAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}

TEST(Assignment, OptimalAgainstBruteForceOnRandomMatrices)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  for (int trial = 0; trial < 300; ++trial)
  {
    const int rows = std::uniform_int_distribution<int>(1, 6)(rng);
    const int cols = std::uniform_int_distribution<int>(1, 6)(rng);
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        c(i, j) = trial % 3 == 0 ? std::min(u(rng), 20.0) : u(rng);  // with cut-off ties, as OSPA has
    const std::vector<int> a = optimalAssignment(c);
    expectValid(c, a);
    EXPECT_NEAR(totalCost(c, a), bruteForce(c), 1e-9) << c;
  }
}

TEST(Assignment, NonFiniteCostsAreRefused)
{
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 2);
  c(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(optimalAssignment(c), std::invalid_argument);
}
