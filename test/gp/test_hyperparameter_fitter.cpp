// SPDX-License-Identifier: BSD-3-Clause
// HyperparameterFitter: recovers known hyperparameters, is seed-reproducible, reaches scikit-learn's optimum;
// every test runs once per optimiser compiled into this build (LBFGSpp where found, NLopt always).
#include <algorithm>
#include <stdexcept>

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

class HyperparameterFitterTest : public ::testing::TestWithParam<FitBackend>
{
protected:
  FitParams params() const
  {
    FitParams fp;
    fp.backend = GetParam();
    return fp;
  }
};
}  // namespace

INSTANTIATE_TEST_SUITE_P(Backends, HyperparameterFitterTest, ::testing::ValuesIn(availableFitBackends()),
                         [](const ::testing::TestParamInfo<FitBackend>& info) { return toString(info.param); });

TEST_P(HyperparameterFitterTest, RecoversKnownHyperparametersFromGpDrawnData)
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
  HyperparameterFitter fitter(params());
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

TEST_P(HyperparameterFitterTest, SameSeedSameResultAndRestartsNeverHurt)
{
  std::mt19937 rng(3);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(60, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  FitParams fp = params();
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

TEST_P(HyperparameterFitterTest, ReachesScikitLearnOptimum)
{
  const auto ref = ajl_gp_test::SklearnReference::load(std::string(TEST_DATA_DIR) + "/gp/sklearn_reference.txt");
  for (const auto& [name, e] : ref.kernels)
  {
    KernelPtr k = name == "two_scale_se" ? KernelPtr(std::make_unique<TwoScaleSeKernel>())
                  : name == "se_ard"     ? KernelPtr(std::make_unique<SeArdKernel>())
                                         : KernelPtr(std::make_unique<Matern52Kernel>());
    GpRegressor model(std::move(k));
    model.fit(ref.X, ref.y);
    FitParams fp = params();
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

TEST_P(HyperparameterFitterTest, TooFewPointsSkipsOptimisation)
{
  GpRegressor model;
  model.fit(Eigen::MatrixXd::Constant(1, 3, 0.2), Eigen::VectorXd::Constant(1, -60.0));
  const Eigen::VectorXd before = model.hyperparameters();
  HyperparameterFitter fitter(params());
  const FitResult r = fitter.fit(model);
  EXPECT_FALSE(r.optimized);
  EXPECT_EQ(model.hyperparameters(), before);
  GpRegressor empty;
  EXPECT_FALSE(fitter.fit(empty).optimized);
}

TEST(HyperparameterFitter, DefaultBackendIsAvailableAndUnknownOnesAreRefused)
{
  const std::vector<FitBackend> available = availableFitBackends();
  ASSERT_FALSE(available.empty());
  EXPECT_EQ(available.front(), defaultFitBackend());
  EXPECT_EQ(FitParams().backend, defaultFitBackend());
  EXPECT_NE(std::find(available.begin(), available.end(), FitBackend::kNlopt), available.end());
  if (std::find(available.begin(), available.end(), FitBackend::kLbfgspp) == available.end())
  {
    FitParams fp;
    fp.backend = FitBackend::kLbfgspp;
    EXPECT_THROW(HyperparameterFitter{fp}, std::invalid_argument);
  }
}
