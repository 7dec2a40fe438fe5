// SPDX-License-Identifier: BSD-3-Clause
// The private AVX2/Eigen dense products (src/gp/dense_kernels.h) against plain Eigen.
#include <gtest/gtest.h>

#include "../../src/gp/dense_kernels.h"

using namespace active_jammer_localization::gp::detail;

TEST(DenseKernels, MultiplyMatchesEigenForEveryShapeAndRemainder)
{
  for (int n : {1, 7, 8, 13, 64, 203})
  {
    for (int m : {1, 3, 4, 9, 130})
    {
      Eigen::MatrixXd Lo = Eigen::MatrixXd::Random(n, n).triangularView<Eigen::Lower>();
      Eigen::MatrixXd Up = Lo.transpose();
      Eigen::MatrixXd D = Eigen::MatrixXd::Random(n, n);
      Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, m);
      Eigen::MatrixXd C;
      multiply(Lo, Shape::kLower, B, C);
      EXPECT_LT((C - Lo * B).cwiseAbs().maxCoeff(), 1e-12 * n) << n << "x" << m;
      multiply(Up, Shape::kUpper, B, C);
      EXPECT_LT((C - Up * B).cwiseAbs().maxCoeff(), 1e-12 * n);
      multiply(D, Shape::kDense, B, C);
      EXPECT_LT((C - D * B).cwiseAbs().maxCoeff(), 1e-12 * n);
      multiply(Up, Shape::kUpper, Lo, C, true);
      EXPECT_LT((C - Up * Lo).cwiseAbs().maxCoeff(), 1e-12 * n);
    }
  }
}

TEST(DenseKernels, LowerInverse)
{
  for (int n : {5, 64, 65, 200, 301})
  {
    Eigen::MatrixXd L = Eigen::MatrixXd::Random(n, n).triangularView<Eigen::Lower>();
    L.diagonal().array() = L.diagonal().array().abs() + 2.0;
    const Eigen::MatrixXd Li = lowerInverse(L);
    EXPECT_LT((Li * L - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-10) << n;
    EXPECT_EQ(Li.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(DenseKernels, SeCrossMatchesEigenExp)
{
  for (int d : {1, 2, 3})
  {
    Eigen::MatrixXd A = Eigen::MatrixXd::Random(37, d), B = Eigen::MatrixXd::Random(11, d) * 3.0;
    Eigen::VectorXd l = Eigen::VectorXd::LinSpaced(d, 0.02, 0.7);
    Eigen::MatrixXd out = Eigen::MatrixXd::Constant(37, 11, 0.25);
    if (!addSeCross(A, B, l, 1.7, out))
    {
      GTEST_SKIP() << "no AVX2 on this CPU";
    }
    for (int i = 0; i < 37; ++i)
    {
      for (int j = 0; j < 11; ++j)
      {
        const double r = ((A.row(i) - B.row(j)).array() / l.transpose().array()).square().sum();
        const double ref = 0.25 + 1.7 * std::exp(-0.5 * r);
        EXPECT_NEAR(out(i, j), ref, 2e-15 * std::abs(ref) + 1e-300) << d << " " << r;
      }
    }
  }
}
