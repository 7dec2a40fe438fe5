// SPDX-License-Identifier: BSD-3-Clause
// The private AVX2/Eigen dense products (src/gp/dense_kernels.h) against plain Eigen.
#include <gtest/gtest.h>

#include "../../src/gp/dense_kernels.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp::detail;
using ajl_gp_test::uniformMatrix;

TEST(DenseKernels, MultiplyMatchesEigenForEveryShapeAndRemainder)
{
  std::mt19937 rng(1);
  for (int n : {1, 7, 8, 13, 64, 203})
  {
    for (int m : {1, 3, 4, 9, 130})
    {
      Eigen::MatrixXd Lo = uniformMatrix(n, n, rng).triangularView<Eigen::Lower>();
      Eigen::MatrixXd Up = Lo.transpose();
      Eigen::MatrixXd D = uniformMatrix(n, n, rng);
      Eigen::MatrixXd B = uniformMatrix(n, m, rng);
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

TEST(DenseKernels, FloatMultiplyAccumulateMatchesEigenForEveryShapeRemainderAndStride)
{
  std::mt19937 rng(4);
  for (int n : {1, 7, 8, 15, 16, 17, 50, 203})
  {
    for (int m : {1, 3, 4, 9, 130})
    {
      const Eigen::MatrixXf Lo = uniformMatrix(n, n, rng).triangularView<Eigen::Lower>().toDenseMatrix().cast<float>();
      const Eigen::MatrixXf Up = Lo.transpose();
      const Eigen::MatrixXf D = uniformMatrix(n, n + 3, rng).cast<float>();
      // B and C as blocks of larger matrices: outer strides differ from the row counts.
      const Eigen::MatrixXf Bbig = uniformMatrix(n + 5, m, rng).cast<float>();
      const auto B = Bbig.topRows(n);
      const Eigen::MatrixXf Bd = uniformMatrix(n + 3, m, rng).cast<float>();
      const Eigen::MatrixXf C0 = uniformMatrix(n, m, rng).cast<float>();
      Eigen::MatrixXf Cbig = Eigen::MatrixXf::Constant(n + 2, m, 7.0f);
      // Bm as a Ref: a const MatrixXf& would copy the block B and lose its outer stride.
      auto check = [&](const Eigen::MatrixXf& A, Shape shape, const Eigen::Ref<const Eigen::MatrixXf>& Bm,
                       const Eigen::MatrixXf& ref) {
        Cbig.topRows(n) = C0;
        multiplyAccumulate(A, shape, Bm, Cbig.topRows(n));
        EXPECT_LT((Cbig.topRows(n) - ref).cwiseAbs().maxCoeff(), 1e-5f * static_cast<float>(n)) << n << "x" << m;
        EXPECT_EQ(Cbig.bottomRows(2).cwiseAbs().minCoeff(), 7.0f) << "rows below the block were written";
        // assign: C = A * B, whatever C held.
        Cbig.topRows(n) = C0;
        multiplyAccumulate(A, shape, Bm, Cbig.topRows(n), true);
        EXPECT_LT((Cbig.topRows(n) - (ref - C0)).cwiseAbs().maxCoeff(), 1e-5f * static_cast<float>(n)) << n;
        EXPECT_EQ(Cbig.bottomRows(2).cwiseAbs().minCoeff(), 7.0f) << "rows below the block were written";
      };
      check(Lo, Shape::kLower, B, C0 + Lo * B);
      check(Up, Shape::kUpper, B, C0 + Up * B);
      check(D, Shape::kDense, Bd, C0 + D * Bd);
    }
  }
  Eigen::MatrixXf C(2, 2);
  EXPECT_THROW(multiplyAccumulate(Eigen::MatrixXf(2, 3), Shape::kDense, Eigen::MatrixXf(2, 2), C),
               std::invalid_argument);
}

TEST(DenseKernels, LowerInverse)
{
  std::mt19937 rng(2);
  for (int n : {5, 64, 65, 200, 301})
  {
    Eigen::MatrixXd L = uniformMatrix(n, n, rng).triangularView<Eigen::Lower>();
    L.diagonal().array() = L.diagonal().array().abs() + 2.0;
    const Eigen::MatrixXd Li = lowerInverse(L);
    EXPECT_LT((Li * L - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-10) << n;
    EXPECT_EQ(Li.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(DenseKernels, SeCrossOfOneAndTwoTermsMatchesEigenExp)
{
  constexpr double kEps = 2.220446049250313e-16;
  std::mt19937 rng(3);
  for (int d : {1, 2, 3})
  {
    Eigen::MatrixXd A = uniformMatrix(37, d, rng), B = uniformMatrix(11, d, rng) * 3.0;
    const Eigen::VectorXd l1 = Eigen::VectorXd::LinSpaced(d, 0.02, 0.7), l2 = Eigen::VectorXd::LinSpaced(d, 1.5, 4.0);
    // Stale values in out must not leak into the result: seCross writes, it does not add.
    Eigen::MatrixXd one = Eigen::MatrixXd::Constant(37, 11, 0.25), two = one;
    if (!seCross(A, B, {{l1, 1.7}}, one))
    {
      GTEST_SKIP() << "no AVX2 on this CPU";
    }
    ASSERT_TRUE(seCross(A, B, {{l1, 1.7}, {l2, 0.6}}, two));
    ASSERT_EQ(two.rows(), 37);
    ASSERT_EQ(two.cols(), 11);
    for (int i = 0; i < 37; ++i)
    {
      for (int j = 0; j < 11; ++j)
      {
        // The exp itself is ~1 ulp; each scaled difference u = (a - b) / l carries the rounding of |a| / l + |b| / l,
        // which reaches r as 2 |u| times that and exp(-r / 2) as half of it.
        auto term = [&](const Eigen::VectorXd& l, double variance, double& input) {
          double r = 0.0;
          input = 0.0;
          for (int k = 0; k < d; ++k)
          {
            const double u = (A(i, k) - B(j, k)) / l(k);
            r += u * u;
            input += std::abs(u) * (std::abs(A(i, k)) + std::abs(B(j, k))) / l(k);
          }
          return variance * std::exp(-0.5 * r);
        };
        double in1 = 0.0, in2 = 0.0;
        const double e1 = term(l1, 1.7, in1), e2 = term(l2, 0.6, in2);
        // kTiny: the exp clamps its argument at -708, so an underflowing term is ~1e-308 instead of 0.
        constexpr double kTiny = 1e-300;
        EXPECT_NEAR(one(i, j), e1, 4.0 * kEps * e1 + 2.0 * kEps * e1 * in1 + kTiny) << d;
        EXPECT_NEAR(two(i, j), e1 + e2, 4.0 * kEps * (e1 + e2) + 2.0 * kEps * (e1 * in1 + e2 * in2) + kTiny) << d;
      }
    }
  }
  Eigen::MatrixXd out;
  EXPECT_FALSE(seCross(Eigen::MatrixXd(3, 2), Eigen::MatrixXd(4, 2), {{Eigen::VectorXd::Ones(3), 1.0}}, out))
      << "lengthscales of the wrong dimension";
}
