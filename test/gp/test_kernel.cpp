// SPDX-License-Identifier: BSD-3-Clause
// The Kernel interface, checked on every kernel: Gram matrix, gradient contraction, bounds, spectral features.
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/matern52_kernel.h"
#include "active_jammer_localization/gp/se_ard_kernel.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

namespace
{
std::vector<std::unique_ptr<Kernel>> allKernels()
{
  std::vector<std::unique_ptr<Kernel>> k;
  k.push_back(std::make_unique<SeArdKernel>(3, 1.3, 0.25));
  k.push_back(std::make_unique<TwoScaleSeKernel>());
  k.push_back(std::make_unique<Matern52Kernel>(3, 0.9, 0.3));
  return k;
}
}  // namespace

TEST(Kernel, GramMatchesCrossAndContractionMatchesFiniteDifferences)
{
  std::mt19937 rng(5);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(9, 3, rng);
  Eigen::MatrixXd W = ajl_gp_test::uniformMatrix(9, 9, rng);
  W = (W + W.transpose()).eval();
  for (auto& k : allKernels())
  {
    KernelWorkspace ws;
    ws.prepare(X);
    const Eigen::MatrixXd K = k->gram(ws);
    EXPECT_LT((K - k->cross(X, X)).cwiseAbs().maxCoeff(), 1e-13) << k->name();
    const Eigen::VectorXd g = k->contractGradient(ws, W);
    const Eigen::VectorXd p = k->logParams();
    for (int i = 0; i < k->numParams(); ++i)
    {
      auto kp = k->clone(), km = k->clone();
      Eigen::VectorXd a = p, b = p;
      a(i) += 1e-6;
      b(i) -= 1e-6;
      kp->setLogParams(a);
      km->setLogParams(b);
      const double fd = (W.cwiseProduct(kp->cross(X, X) - km->cross(X, X))).sum() / 2e-6;
      EXPECT_NEAR(g(i), fd, 1e-6 * std::max(1.0, std::abs(fd))) << k->name() << " param " << i;
    }
  }
}

TEST(Kernel, RejectsWrongDimensionAndNonFiniteParameters)
{
  for (auto& k : allKernels())
  {
    EXPECT_THROW(k->cross(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
    Eigen::VectorXd p = k->logParams();
    p(0) = std::nan("");
    EXPECT_THROW(k->setLogParams(p), std::invalid_argument);
    EXPECT_THROW(k->setLogParams(Eigen::VectorXd::Zero(1)), std::invalid_argument);
  }
}

TEST(Kernel, SpectralFeaturesApproximateTheKernel)
{
  std::mt19937 rng(11);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(20, 3, rng);
  for (auto& k : allKernels())
  {
    const SpectralFeatures f = k->spectralFeatures(20000, rng);
    const Eigen::MatrixXd phi = f.evaluate(X);
    const Eigen::MatrixXd approx = phi * phi.transpose();
    const Eigen::MatrixXd exact = k->cross(X, X);
    // Monte Carlo error ~ variance * sqrt(2 / M) ~ 1e-2 relative.
    EXPECT_LT((approx - exact).cwiseAbs().maxCoeff(), 0.05 * exact.maxCoeff()) << k->name();
  }
}

TEST(Kernel, SampledParametersStayInsideTheBox)
{
  std::mt19937 rng(2);
  for (auto& k : allKernels())
  {
    for (int i = 0; i < 20; ++i)
    {
      const Eigen::VectorXd p = k->sampleLogParams(rng);
      EXPECT_TRUE((p.array() >= k->lowerBounds().array()).all() && (p.array() <= k->upperBounds().array()).all());
    }
  }
}
