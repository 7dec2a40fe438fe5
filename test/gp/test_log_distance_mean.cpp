// SPDX-License-Identifier: BSD-3-Clause
// LogDistanceMean: value/gradient, joint LML gradient, recovery of the source position.
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/floor_readings.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/log_distance_mean.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

namespace
{
constexpr double kAreaM = 200.0;  // L: normalised px, py in [0, 1]

LogDistanceMean::Params meanParams()
{
  LogDistanceMean::Params p;
  p.length_scale_m = kAreaM;
  return p;
}
}  // namespace

TEST(LogDistanceMean, ValueAndGradient)
{
  LogDistanceMean m(meanParams());
  Eigen::VectorXd p(4);
  p << 0.4, 0.6, -20.0, 2.2;
  m.setParams(p);
  Eigen::MatrixXd X(3, 3);
  X << 0.4, 0.6, 0.0,      // at the source: d = d0
      0.9, 0.1, 0.3,       // far
      0.402, 0.601, 0.0;   // 0.45 m away: inside d0
  const Eigen::VectorXd raw = m.rawValue(X);
  EXPECT_NEAR(raw(0), -20.0, 1e-12);
  EXPECT_NEAR(raw(1), -20.0 - 22.0 * std::log10(kAreaM * std::hypot(0.5, 0.5)), 1e-10);
  EXPECT_NEAR(raw(2), -20.0, 1e-12);
  const TargetScaling s{-70.0, 8.0};
  EXPECT_NEAR(m.value(X, s)(1), (raw(1) + 70.0) / 8.0, 1e-12);
  const Eigen::MatrixXd G = m.gradient(X, s);
  for (int k = 0; k < 4; ++k)
  {
    Eigen::VectorXd a = p, b = p;
    a(k) += 1e-7;
    b(k) -= 1e-7;
    LogDistanceMean ma(meanParams()), mb(meanParams());
    ma.setParams(a);
    mb.setParams(b);
    const double fd = (ma.value(X, s)(1) - mb.value(X, s)(1)) / 2e-7;
    EXPECT_NEAR(G(1, k), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "param " << k;
  }
  EXPECT_EQ(G(0, 0), 0.0);  // flat inside d0
  EXPECT_THROW(m.setParams(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_EQ(m.theta(), Eigen::Vector2d(0.4, 0.6));
}

TEST(LogDistanceMean, RecoversSourceFromNoiselessDataWithRandomFloor)
{
  for (unsigned seed : {1u, 2u, 3u, 4u})
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.15, 0.85);
    const Eigen::Vector2d source(u(rng), u(rng));
    const double floor_dbm = std::uniform_real_distribution<double>(-95.0, -80.0)(rng);
    Eigen::MatrixXd X = ajl_gp_test::randomRows(60, 3, rng);
    X.col(2).setZero();
    Eigen::VectorXd y(60);
    for (int i = 0; i < 60; ++i)
    {
      const double d = std::max(kAreaM * (X.row(i).head<2>().transpose() - source).norm(), 1.0);
      y(i) = std::max(-25.0 - 10.0 * 2.7 * std::log10(d), floor_dbm);
    }
    // Candidate positions: a 2 m grid over the area.
    const int g = static_cast<int>(kAreaM / 2.0);
    Eigen::MatrixXd cand(g * g, 2);
    for (int i = 0; i < g; ++i)
    {
      for (int j = 0; j < g; ++j)
      {
        cand.row(i * g + j) << (i + 0.5) / g, (j + 0.5) / g;
      }
    }
    auto mean = std::make_unique<LogDistanceMean>(meanParams());
    mean->setCandidatePoints(cand);
    GpRegressor model(std::make_unique<TwoScaleSeKernel>(), std::move(mean));
    model.fit(X, y, floorNoiseScale(y, floor_dbm));
    FitParams fp;
    fp.restarts = 6;
    fp.max_iterations = 500;
    fp.gradient_tolerance = 1e-7;
    fp.seed = seed;
    HyperparameterFitter(fp).fit(model);
    ASSERT_TRUE(model.theta().has_value());
    EXPECT_LT(kAreaM * (*model.theta() - source).norm(), 2.0) << "seed " << seed << " floor " << floor_dbm;
  }
}

TEST(LogDistanceMean, StartPointsComeFromBestReadingsAndCandidates)
{
  LogDistanceMean m(meanParams());
  Eigen::MatrixXd cand(2, 2);
  cand << 0.0, 0.0, 1.0, 1.0;
  m.setCandidatePoints(cand);
  std::mt19937 rng(4);
  Eigen::MatrixXd X = ajl_gp_test::randomRows(10, 3, rng);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(10, -90.0);
  y(3) = -40.0;
  m.adaptToData(X, y);
  // Not yet fitted: theta starts at the best reading.
  EXPECT_NEAR((m.theta() - X.row(3).head<2>().transpose()).norm(), 0.0, 1e-12);
  const auto starts = m.startPoints(X, y, 4, rng);
  ASSERT_EQ(starts.size(), 4u);
  EXPECT_NEAR((starts[0].head<2>() - X.row(3).head<2>().transpose()).norm(), 0.0, 1e-12);
  for (const auto& s : starts)
  {
    EXPECT_TRUE((s.array() >= m.lowerBounds().array()).all() && (s.array() <= m.upperBounds().array()).all());
  }
}
