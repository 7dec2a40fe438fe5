// SPDX-License-Identifier: BSD-3-Clause
// GpRegressor: LML + gradient, scikit-learn reference, closed-form posterior, incremental updates, degenerate data.
#include <gtest/gtest.h>

#include <limits>

#include "active_jammer_localization/gp/constant_mean.h"
#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/log_distance_mean.h"
#include "active_jammer_localization/gp/matern52_kernel.h"
#include "active_jammer_localization/gp/merged_readings.h"
#include "active_jammer_localization/gp/se_ard_kernel.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "active_jammer_localization/gp/zero_mean.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;
using ajl_gp_test::expectGradientMatches;
using ajl_gp_test::fdGradient;

namespace
{
KernelPtr makeKernel(const std::string& name)
{
  if (name == "two_scale_se")
  {
    return std::make_unique<TwoScaleSeKernel>();
  }
  if (name == "se_ard")
  {
    return std::make_unique<SeArdKernel>();
  }
  return std::make_unique<Matern52Kernel>();
}

const ajl_gp_test::SklearnReference& reference()
{
  static const auto ref = ajl_gp_test::SklearnReference::load(std::string(TEST_DATA_DIR) + "/gp/sklearn_reference.txt");
  return ref;
}
}  // namespace

TEST(GpRegressor, LmlGradientMatchesFiniteDifferencesForEveryKernelAndMean)
{
  std::mt19937 rng(7);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(25, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(25);
  w.head(5).setConstant(10.0);  // heteroscedastic floor-like readings
  for (const std::string kn : {"two_scale_se", "se_ard", "matern52_ard"})
  {
    for (int mean_kind = 0; mean_kind < 3; ++mean_kind)
    {
      MeanFunctionPtr mean;
      if (mean_kind == 0)
      {
        mean = std::make_unique<ZeroMean>();
      }
      else if (mean_kind == 1)
      {
        mean = std::make_unique<ConstantMean>(0.3);
      }
      else
      {
        LogDistanceMean::Params p;
        p.length_scale_m = 300.0;
        mean = std::make_unique<LogDistanceMean>(p);
      }
      GpRegressor model(makeKernel(kn), std::move(mean));
      model.fit(X, y, w);
      std::vector<Eigen::VectorXd> hs = model.sampleHyperparameters(2, rng);
      hs.push_back(model.hyperparameters());
      for (const auto& h : hs)
      {
        Eigen::VectorXd g;
        const double lml = model.lmlAndGradient(h, &g);
        ASSERT_TRUE(std::isfinite(lml));
        SCOPED_TRACE(kn + " mean " + std::to_string(mean_kind));
        expectGradientMatches(g, fdGradient(model, h));
      }
    }
  }
}

TEST(GpRegressor, LmlAndGradientMatchScikitLearn)
{
  const auto& ref = reference();
  for (const auto& [name, e] : ref.kernels)
  {
    GpParams params;
    params.alpha = 1e-10;  // as GaussianProcessRegressor(alpha=1e-10)
    GpRegressor model(makeKernel(name), nullptr, params);
    model.fit(ref.X, ref.y);
    ASSERT_EQ(model.numHyperparameters(), e.theta.size()) << name;
    Eigen::VectorXd g;
    const double lml = model.lmlAndGradient(e.theta, &g);
    EXPECT_NEAR(lml, e.lml, 1e-8 * std::abs(e.lml)) << name;
    for (Eigen::Index i = 0; i < g.size(); ++i)
    {
      EXPECT_NEAR(g(i), e.grad(i), 1e-6 * std::max(1.0, std::abs(e.grad(i)))) << name << " component " << i;
    }
    // The conditioned state reports the same LML.
    model.setHyperparameters(e.theta);
    EXPECT_NEAR(model.logMarginalLikelihood(), e.lml, 1e-8 * std::abs(e.lml)) << name;
  }
}

TEST(GpRegressor, PosteriorMatchesClosedFormOnThreePoints)
{
  // 1-D SE kernel, s^2 = 1.5, l = 0.4, noise 0.1 (standardised units).
  GpParams params;
  params.noise_variance = 0.1;
  params.alpha = 0.0;
  GpRegressor model(std::make_unique<SeArdKernel>(1, 1.5, 0.4), nullptr, params);
  Eigen::MatrixXd X(3, 1);
  X << 0.0, 0.5, 1.2;
  Eigen::VectorXd y(3);
  y << -60.0, -55.0, -72.0;
  model.fit(X, y);

  const double ybar = y.mean();
  const double sd = std::sqrt((y.array() - ybar).square().mean());
  const Eigen::VectorXd ys = (y.array() - ybar) / sd;
  auto k = [](double a, double b) { return 1.5 * std::exp(-0.5 * (a - b) * (a - b) / 0.16); };
  Eigen::Matrix3d K;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      K(i, j) = k(X(i, 0), X(j, 0)) + (i == j ? 0.1 : 0.0);
    }
  }
  const Eigen::Matrix3d Kinv = K.inverse();
  Eigen::MatrixXd Q(2, 1);
  Q << 0.25, 2.0;
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  for (int q = 0; q < 2; ++q)
  {
    Eigen::Vector3d ks;
    for (int i = 0; i < 3; ++i)
    {
      ks(i) = k(Q(q, 0), X(i, 0));
    }
    EXPECT_NEAR(mean(q), ybar + sd * ks.dot(Kinv * ys), 1e-10);
    EXPECT_NEAR(var(q), sd * sd * (1.5 - ks.dot(Kinv * ks)), 1e-10);
  }
  const double lml = -0.5 * ys.dot(Kinv * ys) - 0.5 * std::log(K.determinant()) - 1.5 * std::log(2 * M_PI);
  EXPECT_NEAR(model.logMarginalLikelihood(), lml, 1e-10);
  EXPECT_NEAR(model.predictMean(Q)(0), mean(0), 1e-12);
  Eigen::VectorXd var_noisy;
  model.predict(Q, mean, var_noisy, true);
  EXPECT_NEAR(var_noisy(0) - var(0), 0.1 * sd * sd, 1e-10);
}

TEST(GpRegressor, VarianceIsNonNegativeEverywhere)
{
  std::mt19937 rng(1);
  GpParams params;
  params.noise_variance = 1e-6;
  GpRegressor model(std::make_unique<TwoScaleSeKernel>(), nullptr, params);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(60, 3, rng);
  model.fit(X, ajl_gp_test::smoothField(X));
  Eigen::MatrixXd Q(5060, 3);
  Q << ajl_gp_test::randomRows(5000, 3, rng), X;  // including the training rows themselves
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  EXPECT_TRUE(mean.allFinite());
  EXPECT_GE(var.minCoeff(), 0.0);
  // At training rows with tiny noise the posterior collapses.
  EXPECT_LT(var.tail(60).maxCoeff(), 1e-2 * var.head(5000).maxCoeff());
}

TEST(GpRegressor, IncrementalUpdateEqualsFullRefit)
{
  std::mt19937 rng(4);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(45, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(45);
  w(40) = 10.0;
  LogDistanceMean::Params lp;
  lp.length_scale_m = 300.0;
  GpRegressor model(std::make_unique<TwoScaleSeKernel>(), std::make_unique<LogDistanceMean>(lp));
  model.fit(X.topRows(35), y.head(35), w.head(35));
  for (int b = 0; b < 5; ++b)
  {
    model.addPoints(X.middleRows(35 + 2 * b, 2), y.segment(35 + 2 * b, 2), w.segment(35 + 2 * b, 2));
  }
  ASSERT_EQ(model.size(), 45);
  GpRegressor full(model);
  full.setHyperparameters(full.hyperparameters());  // a full factorisation, same data and scaling
  const Eigen::MatrixXd Q = ajl_gp_test::randomRows(500, 3, rng);
  Eigen::VectorXd m1, v1, m2, v2;
  model.predict(Q, m1, v1);
  full.predict(Q, m2, v2);
  EXPECT_LT((m1 - m2).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((v1 - v2).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(model.logMarginalLikelihood(), full.logMarginalLikelihood(), 1e-8);
}

TEST(GpRegressor, MergedRowsWithReplicateTermsEqualTheReadingsThemselves)
{
  // 14 cells, 1-6 readings each (heteroscedastic: floor-like readings with scale 10), alpha = 0: merging is exact.
  std::mt19937 rng(21);
  const Eigen::MatrixXd cells = ajl_gp_test::randomRows(14, 3, rng);
  std::uniform_int_distribution<int> reps(1, 6);
  std::normal_distribution<double> noise(0.0, 1.5);
  std::vector<Eigen::RowVectorXd> xs;
  std::vector<double> ys, ws;
  const Eigen::VectorXd f = ajl_gp_test::smoothField(cells);
  for (Eigen::Index c = 0; c < cells.rows(); ++c)
    for (int k = reps(rng); k > 0; --k)
    {
      xs.push_back(cells.row(c));
      ys.push_back(f(c) + noise(rng));
      ws.push_back(k % 3 == 0 ? 10.0 : 1.0);
    }
  const Eigen::Index n = static_cast<Eigen::Index>(ys.size());
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd y(n), w(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    X.row(i) = xs[static_cast<std::size_t>(i)];
    y(i) = ys[static_cast<std::size_t>(i)];
    w(i) = ws[static_cast<std::size_t>(i)];
  }
  ASSERT_GT(n, 30);
  MergedReadings table(3);
  table.add(X, y, w);
  ASSERT_EQ(table.cells(), 14);
  Eigen::MatrixXd Xm;
  Eigen::VectorXd ym, wm;
  table.rows(table.all(), Xm, ym, wm);

  GpParams exact;
  exact.alpha = 0.0;
  for (int mean_kind = 0; mean_kind < 2; ++mean_kind)
  {
    auto makeMean = [&]() -> MeanFunctionPtr {
      if (mean_kind == 0)
        return std::make_unique<ZeroMean>();
      return std::make_unique<ConstantMean>(0.2);
    };
    GpRegressor raw(std::make_unique<TwoScaleSeKernel>(), makeMean(), exact);
    raw.fit(X, y, w);
    GpRegressor merged(std::make_unique<TwoScaleSeKernel>(), makeMean(), exact);
    merged.fit(Xm, ym, wm, table.replicates(table.all(), table.scaling()));
    ASSERT_EQ(merged.size(), 14);
    EXPECT_NEAR(merged.scaling().offset, raw.scaling().offset, 1e-12);
    EXPECT_NEAR(merged.scaling().scale, raw.scaling().scale, 1e-12);
    EXPECT_NEAR(merged.logMarginalLikelihood(), raw.logMarginalLikelihood(), 1e-8);

    std::vector<Eigen::VectorXd> hs = raw.sampleHyperparameters(3, rng);
    hs.push_back(raw.hyperparameters());
    for (const Eigen::VectorXd& h : hs)
    {
      Eigen::VectorXd g_raw, g_merged;
      const double l_raw = raw.lmlAndGradient(h, &g_raw);
      const double l_merged = merged.lmlAndGradient(h, &g_merged);
      EXPECT_NEAR(l_merged, l_raw, 1e-7 * std::max(1.0, std::abs(l_raw)));
      EXPECT_LT((g_merged - g_raw).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, g_raw.cwiseAbs().maxCoeff()));
      expectGradientMatches(g_merged, fdGradient(merged, h));
    }
    const Eigen::VectorXd h = hs.front();
    raw.setHyperparameters(h);
    merged.setHyperparameters(h);
    const Eigen::MatrixXd Q = ajl_gp_test::randomRows(300, 3, rng);
    Eigen::VectorXd m1, v1, m2, v2;
    raw.predict(Q, m1, v1);
    merged.predict(Q, m2, v2);
    EXPECT_LT((m1 - m2).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, m1.cwiseAbs().maxCoeff()));
    EXPECT_LT((v1 - v2).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, v1.maxCoeff()));
    // Single readings appended to merged rows stay exact (the terms are kept).
    const Eigen::MatrixXd Xn = cells.topRows(3);
    const Eigen::VectorXd yn = f.head(3).array() + 1.0;
    raw.addPoints(Xn, yn);
    merged.addPoints(Xn, yn);
    EXPECT_NEAR(merged.logMarginalLikelihood(), raw.logMarginalLikelihood(), 1e-7 * std::abs(raw.logMarginalLikelihood()));
    raw.predict(Q, m1, v1);
    merged.predict(Q, m2, v2);
    EXPECT_LT((m1 - m2).cwiseAbs().maxCoeff(), 1e-7 * std::max(1.0, m1.cwiseAbs().maxCoeff()));
  }
  // A plain fit() drops the terms.
  GpRegressor again;
  again.fit(Xm, ym, wm, table.replicates(table.all(), table.scaling()));
  again.fit(Xm, ym, wm);
  EXPECT_EQ(again.replicates().extra_readings, 0);
  EXPECT_THROW(again.fit(Xm, ym, wm, ReplicateTerms{TargetScaling{0.0, 0.0}, 0, 0.0, 0.0}), std::invalid_argument);
}

TEST(GpRegressor, WithoutDataPredictsThePrior)
{
  GpRegressor model;
  Eigen::VectorXd mean, var;
  model.predict(Eigen::MatrixXd::Zero(4, 3), mean, var);
  EXPECT_TRUE(mean.isZero());
  EXPECT_NEAR(var(0), model.kernel().diag(Eigen::MatrixXd::Zero(1, 3))(0), 1e-12);
  EXPECT_EQ(model.factorStatus().decomposition, Decomposition::kNone);
  EXPECT_EQ(model.bestObserved(), -std::numeric_limits<double>::infinity());
  model.addPoints(Eigen::MatrixXd::Zero(1, 3), Eigen::VectorXd::Constant(1, -50.0));  // first point via addPoints
  EXPECT_EQ(model.size(), 1);
  EXPECT_NEAR(model.predictMean(Eigen::MatrixXd::Zero(1, 3))(0), -50.0, 1e-6);
}

TEST(GpRegressor, SinglePointAndConstantReadings)
{
  GpRegressor one;
  one.fit(Eigen::MatrixXd::Constant(1, 3, 0.5), Eigen::VectorXd::Constant(1, -80.0));
  EXPECT_NEAR(one.predictMean(Eigen::MatrixXd::Constant(1, 3, 0.5))(0), -80.0, 1e-9);
  EXPECT_EQ(one.scaling().scale, 1.0);

  std::mt19937 rng(9);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(20, 3, rng);
  GpRegressor flat;
  flat.fit(X, Eigen::VectorXd::Constant(20, -95.0));
  EXPECT_TRUE(flat.dataStatus().constant_targets);
  Eigen::VectorXd mean, var;
  flat.predict(ajl_gp_test::randomRows(100, 3, rng), mean, var);
  EXPECT_LT((mean.array() + 95.0).abs().maxCoeff(), 1e-9);
  EXPECT_TRUE(var.allFinite());
}

TEST(GpRegressor, NonFiniteReadingsAreRejectedAndCounted)
{
  std::mt19937 rng(2);
  Eigen::MatrixXd X = ajl_gp_test::randomRows(10, 3, rng);
  Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  y(2) = std::numeric_limits<double>::quiet_NaN();
  y(5) = std::numeric_limits<double>::infinity();
  X(7, 1) = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd w = Eigen::VectorXd::Ones(10);
  w(8) = -1.0;
  GpRegressor model;
  model.fit(X, y, w);
  EXPECT_EQ(model.size(), 6);
  EXPECT_EQ(model.dataStatus().rejected_nonfinite, 4);
  EXPECT_FALSE(model.dataStatus().last_warning.empty());
  EXPECT_TRUE(model.y().allFinite());
  model.addPoints(X.topRows(1), Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity()));
  EXPECT_EQ(model.size(), 6);
  EXPECT_EQ(model.dataStatus().rejected_nonfinite, 5);
  EXPECT_TRUE(std::isfinite(model.logMarginalLikelihood()));
  EXPECT_THROW(model.fit(X, y.head(3)), std::invalid_argument);
  EXPECT_THROW(model.fit(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(GpRegressor, DuplicatesAndExtremeValuesStayFinite)
{
  std::mt19937 rng(3);
  Eigen::MatrixXd X(30, 3);
  X << ajl_gp_test::randomRows(10, 3, rng), ajl_gp_test::randomRows(10, 3, rng), Eigen::MatrixXd::Constant(10, 3, 0.3);
  Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  y(0) = 1e8;
  y(1) = -1e8;
  GpRegressor model;
  model.fit(X, y);
  EXPECT_EQ(model.dataStatus().duplicates, 9);
  Eigen::VectorXd mean, var;
  model.predict(ajl_gp_test::randomRows(200, 3, rng), mean, var);
  EXPECT_TRUE(mean.allFinite());
  EXPECT_TRUE(var.allFinite());
  EXPECT_GE(var.minCoeff(), 0.0);
  EXPECT_TRUE(std::isfinite(model.logMarginalLikelihood()));
}

TEST(GpRegressor, SingularKernelFallsBackToJitterWithoutCrashing)
{
  GpParams params;
  params.noise_variance = 1e-300;  // no noise at all
  params.noise_min = 1e-300;
  params.alpha = 0.0;
  params.fit_noise = false;
  GpRegressor model(std::make_unique<SeArdKernel>(3, 1.0, 10.0), nullptr, params);
  std::mt19937 rng(8);
  Eigen::MatrixXd X(40, 3);
  X << Eigen::MatrixXd::Constant(20, 3, 0.5), ajl_gp_test::randomRows(20, 3, rng) * 1e-3;
  model.fit(X, ajl_gp_test::smoothField(X));
  EXPECT_NE(model.factorStatus().decomposition, Decomposition::kLlt);
  EXPECT_GT(model.factorStatus().jitter, 0.0);
  Eigen::VectorXd mean, var;
  model.predict(ajl_gp_test::randomRows(50, 3, rng), mean, var);
  EXPECT_TRUE(mean.allFinite());
  EXPECT_TRUE(var.allFinite());
  model.addPoints(Eigen::MatrixXd::Constant(2, 3, 0.5), Eigen::VectorXd::Constant(2, -70.0));
  model.predict(ajl_gp_test::randomRows(50, 3, rng), mean, var);
  EXPECT_TRUE(mean.allFinite());
}

TEST(GpRegressor, PosteriorSamplesInterpolateTheData)
{
  std::mt19937 rng(6);
  GpParams params;
  params.noise_variance = 1e-4;
  GpRegressor model(std::make_unique<SeArdKernel>(3, 1.0, 0.3), nullptr, params);
  const Eigen::MatrixXd X = ajl_gp_test::randomRows(30, 3, rng);
  const Eigen::VectorXd y = ajl_gp_test::smoothField(X);
  model.fit(X, y);
  const Eigen::MatrixXd Q = ajl_gp_test::randomRows(300, 3, rng);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  Eigen::VectorXd avg = Eigen::VectorXd::Zero(300);
  const int draws = 60;
  for (int s = 0; s < draws; ++s)
  {
    const Eigen::VectorXd f = model.samplePosterior(Q, rng, 1024);
    ASSERT_TRUE(f.allFinite());
    avg += f / draws;
    const Eigen::VectorXd at_data = model.samplePosterior(X, rng, 1024);
    EXPECT_LT((at_data - y).cwiseAbs().maxCoeff(), 0.5);  // dB: the noise is ~0.05 dB here
  }
  // Sample mean within ~4 standard errors of the posterior mean.
  const Eigen::ArrayXd se = (var.array() / draws).sqrt() + 0.05;
  EXPECT_LT(((avg - mean).array().abs() / se).maxCoeff(), 5.0);
}
