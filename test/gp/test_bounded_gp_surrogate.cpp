// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/gp/bounded_gp_surrogate.h"
#include "active_jammer_localization/gp/exact_gp_surrogate.h"
#include "gp_test_utils.h"

using namespace active_jammer_localization::gp;

namespace
{
/** @brief A 30 x 30 grid of cells (features in [0, 1]^2, height 0) and readings of a smooth field at cells. */
struct Stream
{
  Eigen::MatrixXd grid;  // 900 x 3
  Eigen::VectorXd field;
  std::mt19937 rng{29};

  Stream() : grid(900, 3)
  {
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 30; ++i)
        grid.row(30 * j + i) << i / 29.0, j / 29.0, 0.0;
    field = ajl_gp_test::smoothField(grid);
  }
  /** @brief b readings at cells drawn from the first `cells` grid cells, noise sd 1 dB; every 5th has scale 10. */
  void batch(int b, int cells, Eigen::MatrixXd& X, Eigen::VectorXd& y, Eigen::VectorXd& w)
  {
    std::uniform_int_distribution<int> pick(0, cells - 1);
    std::normal_distribution<double> noise(0.0, 1.0);
    X.resize(b, 3);
    y.resize(b);
    w.resize(b);
    for (int r = 0; r < b; ++r)
    {
      const int c = pick(rng);
      X.row(r) = grid.row(c);
      y(r) = field(c) + noise(rng);
      w(r) = r % 5 == 4 ? 10.0 : 1.0;
    }
  }
};

SurrogateParams params(int exact_max, int inducing_max, int lml_max, int refit_every)
{
  SurrogateParams p;
  p.refit.refit_every = refit_every;
  p.refit.refit_cold = false;
  p.refit.warm_max_fit_iterations = 20;
  p.refit.max_fit_iterations = 30;
  p.refit.restarts = 1;
  p.refit.lml_max_cells = lml_max;
  p.bounds.exact_max_readings = exact_max;
  p.bounds.inducing_max = inducing_max;
  p.fit.seed = 3;
  p.capacity = 16;
  return p;
}

GpRegressor exactPrototype()
{
  GpParams g;
  g.alpha = 0.0;  // merging is exact for alpha = 0 (alpha is added per row)
  return GpRegressor(nullptr, nullptr, g);
}

void append(Eigen::MatrixXd& X, Eigen::VectorXd& y, Eigen::VectorXd& w, const Eigen::MatrixXd& Xb,
            const Eigen::VectorXd& yb, const Eigen::VectorXd& wb)
{
  const Eigen::Index n = X.rows();
  X.conservativeResize(n + Xb.rows(), 3);
  X.bottomRows(Xb.rows()) = Xb;
  y.conservativeResize(n + yb.size());
  y.tail(yb.size()) = yb;
  w.conservativeResize(n + wb.size());
  w.tail(wb.size()) = wb;
}
}  // namespace

TEST(BoundedGpSurrogate, BelowExactMaxReadingsItIsTheExactSurrogateBitForBit)
{
  Stream s;
  const SurrogateParams p = params(60, 300, 200, 2);
  BoundedGpSurrogate bounded(exactPrototype(), s.grid, p);
  ExactGpSurrogate exact(exactPrototype(), s.grid, p);
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  for (int b = 0; b < 6; ++b)
  {
    s.batch(b == 0 ? 20 : 6, 80, X, y, w);  // revisits: duplicates stay rows in the exact regime
    const SurrogateUpdate ub = bounded.update(X, y, w), ue = exact.update(X, y, w);
    EXPECT_EQ(ub.decision.refit, ue.decision.refit);
    EXPECT_EQ(bounded.mean(), exact.mean()) << b;
    EXPECT_EQ(bounded.variance(), exact.variance()) << b;
    EXPECT_EQ(bounded.model().hyperparameters(), exact.model().hyperparameters()) << b;
  }
  EXPECT_EQ(bounded.regime(), Regime::kExact);
  const SurrogateStats st = bounded.stats();
  EXPECT_EQ(st.readings, 50);
  EXPECT_EQ(st.rows, 50);
  EXPECT_LT(st.cells, 50);  // the table knows the cells even in the exact regime
  EXPECT_EQ(bounded.refitPolicy().refits(), exact.refitPolicy().refits());
}

TEST(BoundedGpSurrogate, MergedRegimeIsTheExactGpOnTheReadingsWhileTheCellsFit)
{
  // Merged from the first reading (exact_max_readings = 0); 60 cells < inducing_max and lml_max_cells: no
  // approximation, only merging. The reference: the exact GP on every raw reading with the same hyperparameters.
  Stream s;
  const SurrogateParams p = params(0, 100, 100, 5);
  BoundedGpSurrogate bounded(exactPrototype(), s.grid, p);
  Eigen::MatrixXd X(0, 3), Xb;
  Eigen::VectorXd y, w, yb, wb;
  for (int b = 0; b < 12; ++b)
  {
    s.batch(b == 0 ? 25 : 15, 40, Xb, yb, wb);  // many revisits: compactions happen between refits
    append(X, y, w, Xb, yb, wb);
    bounded.update(Xb, yb, wb);
    ASSERT_EQ(bounded.regime(), Regime::kMerged);
    // The reference: every raw reading, the model's hyperparameters and its scaling (that of the raw readings at
    // its last refit).
    GpRegressor raw = exactPrototype();
    raw.setHyperparameters(bounded.model().hyperparameters());
    raw.fit(X, y, w, ReplicateTerms{bounded.model().scaling(), 0, 0.0, 0.0});
    Eigen::VectorXd mean, var;
    raw.predict(s.grid, mean, var);
    EXPECT_LT((bounded.mean() - mean).cwiseAbs().maxCoeff(), 2e-4 * std::max(1.0, mean.cwiseAbs().maxCoeff())) << b;
    EXPECT_LT((bounded.variance() - var).cwiseAbs().maxCoeff(), 2e-3 * var.maxCoeff()) << b;
  }
  const SurrogateStats st = bounded.stats();
  EXPECT_EQ(st.readings, 25 + 11 * 15);
  EXPECT_LE(st.cells, 40);
  EXPECT_LE(st.centres, st.cells);  // every cell of the last rebuild is a row: nothing aggregated
  EXPECT_LE(st.rows, 2 * st.cells);
  EXPECT_GT(st.rebuilds, bounded.refitPolicy().refits());  // compactions besides the refits
  EXPECT_LE(st.lml_rows, st.cells);
}

TEST(BoundedGpSurrogate, TheSwitchIsContinuous)
{
  // 40 readings exact, then a batch that crosses exact_max_readings = 40 without a refit: the merged posterior is
  // the exact surrogate's after the same batch (same hyperparameters and scaling, cells < inducing_max).
  Stream s;
  SurrogateParams p = params(40, 300, 200, 1000);
  BoundedGpSurrogate bounded(exactPrototype(), s.grid, p);
  ExactGpSurrogate exact(exactPrototype(), s.grid, p);
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  s.batch(40, 50, X, y, w);
  bounded.update(X, y, w);
  exact.update(X, y, w);
  s.batch(10, 50, X, y, w);
  const SurrogateUpdate u = bounded.update(X, y, w);
  exact.update(X, y, w);
  EXPECT_FALSE(u.decision.refit);
  EXPECT_EQ(bounded.regime(), Regime::kMerged);
  EXPECT_EQ(bounded.model().hyperparameters(), exact.model().hyperparameters());
  EXPECT_LT((bounded.mean() - exact.mean()).cwiseAbs().maxCoeff(), 2e-4 * exact.mean().cwiseAbs().maxCoeff());
  EXPECT_LT((bounded.variance() - exact.variance()).cwiseAbs().maxCoeff(), 2e-3 * exact.variance().maxCoeff());
  EXPECT_EQ(bounded.refitPolicy().updates(), 2);
  EXPECT_EQ(bounded.stats().readings, 50);
}

TEST(BoundedGpSurrogate, CostStaysBoundedAndEveryReadingIsCounted)
{
  // 6000 readings over 600 cells, inducing_max 40, lml_max_cells 30: the rows never exceed twice the centres, the
  // refits' LML never more than 30 rows, and every reading is in the statistics.
  Stream s;
  const SurrogateParams p = params(100, 40, 30, 4);
  BoundedGpSurrogate bounded(GpRegressor(), s.grid, p);
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  long sent = 0;
  for (int b = 0; b < 60; ++b)
  {
    s.batch(100, 600, X, y, w);
    sent += 100;
    bounded.update(X, y, w);
    const SurrogateStats st = bounded.stats();
    EXPECT_EQ(st.readings, sent);
    if (st.regime == Regime::kMerged)
    {
      EXPECT_LE(st.rows, 2 * 40) << b;
      EXPECT_LE(st.centres, 40);
    }
    if (b >= 8)  // a refit since the switch (every 4 updates): its LML had at most lml_max_cells rows
    {
      EXPECT_LE(st.lml_rows, 30) << b;
    }
    ASSERT_TRUE(bounded.mean().allFinite());
    ASSERT_TRUE(bounded.variance().allFinite());
    ASSERT_GE(bounded.variance().minCoeff(), 0.0);
  }
  const SurrogateStats st = bounded.stats();
  EXPECT_EQ(st.regime, Regime::kMerged);
  EXPECT_EQ(st.cells, static_cast<long>(bounded.readings().cells()));
  EXPECT_GT(st.cells, 500);
  EXPECT_EQ(st.centres, 40);
  long in_cells = 0;
  for (Eigen::Index c = 0; c < bounded.readings().cells(); ++c)
    in_cells += bounded.readings().count(c);
  EXPECT_EQ(in_cells, sent);
  EXPECT_EQ(bounded.refitPolicy().failures(), 0);

  // The centres: half at the highest merged readings (the best cell among them), and deterministic.
  const MergedReadings& t = bounded.readings();
  Eigen::Index best = 0;
  for (Eigen::Index c = 1; c < t.cells(); ++c)
    if (t.mean(c) > t.mean(best))
      best = c;
  EXPECT_NE(std::find(bounded.centres().begin(), bounded.centres().end(), best), bounded.centres().end());
  // The approximate posterior still follows the field where readings are dense (RMSE over the 600 visited cells
  // well below the field's spread).
  const Eigen::VectorXd err = bounded.mean().head(600) - s.field.head(600);
  const double rmse = std::sqrt(err.squaredNorm() / 600.0);
  const double spread = std::sqrt((s.field.head(600).array() - s.field.head(600).mean()).square().mean());
  EXPECT_LT(rmse, 0.5 * spread);
}

TEST(BoundedGpSurrogate, GrowthBeyondTheLmlCellsNoLongerTriggersRefits)
{
  // Refits on 20 % growth, at least every 6th update; lml_max_cells 30. Each batch visits 20 new cells: while the
  // cells fit in the LML, growth refits often; once they exceed 30, only every 6th update refits (the fit's input
  // no longer grows).
  Stream s;
  SurrogateParams p = params(20, 400, 30, 6);
  p.refit.refit_growth = 0.2;
  BoundedGpSurrogate bounded(GpRegressor(), s.grid, p);
  std::vector<int> refit_at;
  for (int b = 0; b < 30; ++b)
  {
    Eigen::MatrixXd X = s.grid.middleRows(20 * b, 20);
    Eigen::VectorXd y = s.field.segment(20 * b, 20), w = Eigen::VectorXd::Ones(20);
    if (bounded.update(X, y, w).decision.refit)
      refit_at.push_back(b);
  }
  ASSERT_EQ(bounded.regime(), Regime::kMerged);
  ASSERT_GE(refit_at.size(), 3u);
  // From the third batch on (60 cells > 30) the gaps are exactly refit_every.
  for (std::size_t i = 1; i < refit_at.size(); ++i)
    if (refit_at[i - 1] >= 2)
      EXPECT_EQ(refit_at[i] - refit_at[i - 1], 6) << refit_at[i - 1];
  EXPECT_EQ(bounded.refitPolicy().refits(), static_cast<int>(refit_at.size()));
}

TEST(BoundedGpSurrogate, SameInputSameNumbers)
{
  Stream a, b;
  const SurrogateParams p = params(50, 20, 20, 3);
  BoundedGpSurrogate s1(GpRegressor(), a.grid, p), s2(GpRegressor(), b.grid, p);
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  for (int k = 0; k < 8; ++k)
  {
    a.batch(30, 300, X, y, w);
    s1.update(X, y, w);
    b.batch(30, 300, X, y, w);
    s2.update(X, y, w);
  }
  EXPECT_EQ(s1.mean(), s2.mean());
  EXPECT_EQ(s1.variance(), s2.variance());
  EXPECT_EQ(s1.centres(), s2.centres());
}

TEST(BoundedGpSurrogate, BadReadingsAreDroppedAndCountedAndBadSettingsThrow)
{
  Stream s;
  BoundedGpSurrogate bounded(GpRegressor(), s.grid, params(0, 20, 20, 1));
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  s.batch(10, 50, X, y, w);
  y(1) = std::numeric_limits<double>::quiet_NaN();
  y(2) = std::numeric_limits<double>::infinity();
  w(3) = 0.0;
  X(4, 0) = std::numeric_limits<double>::quiet_NaN();
  bounded.update(X, y, w);
  EXPECT_EQ(bounded.stats().rejected, 4);
  EXPECT_EQ(bounded.stats().readings, 6);
  EXPECT_TRUE(bounded.mean().allFinite());
  Eigen::VectorXd nan = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(bounded.update(X.topRows(2), nan, Eigen::VectorXd()).decision.refit);  // nothing left: no update
  EXPECT_EQ(bounded.refitPolicy().updates(), 1);
  EXPECT_THROW(bounded.update(X.topRows(2), y.head(3), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(BoundedGpSurrogate(GpRegressor(), s.grid, params(-1, 20, 20, 1)), std::invalid_argument);
  EXPECT_THROW(BoundedGpSurrogate(GpRegressor(), s.grid, params(10, 0, 20, 1)), std::invalid_argument);
  EXPECT_THROW(BoundedGpSurrogate(GpRegressor(), s.grid, params(10, 10, 1, 1)), std::invalid_argument);
}
