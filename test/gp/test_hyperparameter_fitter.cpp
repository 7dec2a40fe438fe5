// SPDX-License-Identifier: BSD-3-Clause
// HyperparameterFitter: recovers known hyperparameters, is seed-reproducible, reaches scikit-learn's optimum.
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/matern52_kernel.h"
#include "active_jammer_localization/gp/se_ard_kernel.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

namespace
{
/** @brief Targets drawn from the GP prior with kernel k plus white noise. */
Eigen::VectorXd drawFromGp(const Kernel& k, const Eigen::MatrixXd& X, double noise, std::mt19937& rng)
{
  Eigen::MatrixXd K = k.cross(X, X);
  K.diagonal().array() += noise;
  const Eigen::MatrixXd L = K.llt().matrixL();
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::VectorXd z(X.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i)
  {
    z(i) = n01(rng);
  }
  return (-70.0 + (L * z).array()).matrix();
}
}  // namespace

TEST(HyperparameterFitter, RecoversKnownHyperparametersFromGpDrawnData)
{
  std::mt19937 rng(12);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(300, 3, rng);
  SeArdKernel truth(3, 25.0, 0.2);  // dB^2, feature units
  Eigen::VectorXd p = truth.logParams();
  p(2) = std::log(0.35);
  p(3) = std::log(0.8);
  truth.setLogParams(p);
  const Eigen::VectorXd y = drawFromGp(truth, X, 0.5, rng);

  GpRegressor model(std::make_unique<SeArdKernel>());
  model.fit(X, y);
  HyperparameterFitter fitter(FitParams{});
  const FitResult r = fitter.fit(model);
  ASSERT_TRUE(r.optimized);
  const Eigen::VectorXd h = model.hyperparameters();
  // Lengthscales within ~30 % (log error 0.3); the variance and noise up to the standardisation scale s^2.
  EXPECT_NEAR(h(1), std::log(0.2), 0.3);
  EXPECT_NEAR(h(2), std::log(0.35), 0.3);
  EXPECT_NEAR(h(3), std::log(0.8), 0.5);
  const double s2 = model.scaling().scale * model.scaling().scale;
  EXPECT_NEAR(std::log(std::exp(h(0)) * s2), std::log(25.0), 0.7);
  EXPECT_NEAR(std::log(model.noiseVariance() * s2), std::log(0.5), 0.4);
}

TEST(HyperparameterFitter, SameSeedSameResultAndRestartsNeverHurt)
{
  std::mt19937 rng(3);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(60, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  FitParams fp;
  fp.seed = 42;
  GpRegressor a, b;
  a.fit(X, y);
  b.fit(X, y);
  HyperparameterFitter fa(fp), fb(fp);
  const FitResult ra = fa.fit(a), rb = fb.fit(b);
  EXPECT_EQ(ra.hyperparameters, rb.hyperparameters);
  EXPECT_EQ(ra.lml, rb.lml);
  // The warm start is one of the starts: more restarts cannot end lower than fewer from the same start.
  GpRegressor c;
  c.fit(X, y);
  std::mt19937 r0(1);
  const FitResult none = HyperparameterFitter(fp).fit(c, 0, r0);
  EXPECT_GE(ra.lml, none.lml - 1e-9);
  EXPECT_GE(ra.lml, GpRegressor(a).logMarginalLikelihood() - 1e-12);
  EXPECT_EQ(ra.starts, fp.restarts + 1);
}

TEST(HyperparameterFitter, ReachesScikitLearnOptimum)
{
  const auto ref = ajl_gp_test::SklearnReference::load(std::string(TEST_DATA_DIR) + "/gp/sklearn_reference.txt");
  for (const auto& [name, e] : ref.kernels)
  {
    KernelPtr k = name == "two_scale_se" ? KernelPtr(std::make_unique<TwoScaleSeKernel>())
                  : name == "se_ard"     ? KernelPtr(std::make_unique<SeArdKernel>())
                                         : KernelPtr(std::make_unique<Matern52Kernel>());
    GpRegressor model(std::move(k));
    model.fit(ref.X, ref.y);
    FitParams fp;
    fp.restarts = 5;
    HyperparameterFitter fitter(fp);
    const FitResult r = fitter.fit(model);
    EXPECT_GE(r.lml, e.optimum_lml - 1e-3) << name;
    // And the LML we report at sklearn's optimum agrees with sklearn's.
    GpRegressor at(model);
    at.setHyperparameters(e.optimum_theta);
    EXPECT_NEAR(at.logMarginalLikelihood(), e.optimum_lml, 1e-6) << name;
  }
}

TEST(HyperparameterFitter, TooFewPointsSkipsOptimisation)
{
  GpRegressor model;
  model.fit(Eigen::MatrixXd::Constant(1, 3, 0.2), Eigen::VectorXd::Constant(1, -60.0));
  const Eigen::VectorXd before = model.hyperparameters();
  HyperparameterFitter fitter;
  const FitResult r = fitter.fit(model);
  EXPECT_FALSE(r.optimized);
  EXPECT_EQ(model.hyperparameters(), before);
  GpRegressor empty;
  EXPECT_FALSE(fitter.fit(empty).optimized);
}
