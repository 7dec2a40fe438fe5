// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/bounded_gp_surrogate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "active_jammer_localization/gp/elapsed.h"
#include "refit_step.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
using Clock = std::chrono::steady_clock;


// Rows may reach this multiple of a rebuild's rows before they are compacted: one O(m^3 + |Q| m^2) rebuild per
// doubling keeps the amortised cost per appended row at O(|Q| m).
constexpr Eigen::Index kCompactRatio = 2;

const SurrogateParams& checked(const SurrogateParams& p)
{
  RefitPolicy::validate(p.refit);
  if (p.bounds.exact_max_readings < 0 || p.bounds.inducing_max < 1)
    throw std::invalid_argument("BoundedGpSurrogate: need exact_max_readings >= 0 and inducing_max >= 1");
  return p;
}
}  // namespace

BoundedGpSurrogate::BoundedGpSurrogate(GpRegressor prototype, Eigen::MatrixXd query, const SurrogateParams& params)
  : prototype_(std::move(prototype))
  , query_(std::move(query))
  , params_(checked(params))
  , table_(prototype_.kernel().dimension())
  , exact_(std::make_unique<ExactGpSurrogate>(prototype_, query_, params_))
  , gp_(prototype_)
  , policy_(params_.refit)
  , rng_(params_.fit.seed ^ 0x5bd1e995u)
{
}

const Eigen::VectorXd& BoundedGpSurrogate::mean() const
{
  return exact_ ? exact_->mean() : cache_->mean();
}

const Eigen::VectorXd& BoundedGpSurrogate::variance() const
{
  return exact_ ? exact_->variance() : cache_->variance();
}

Eigen::VectorXd BoundedGpSurrogate::varianceAfter(const std::vector<int>& at) const
{
  return exact_ ? exact_->varianceAfter(at) : cache_->varianceAfter(gp_, at);
}

const GpRegressor& BoundedGpSurrogate::model() const
{
  return exact_ ? exact_->model() : gp_;
}

const RefitPolicy& BoundedGpSurrogate::refitPolicy() const
{
  return exact_ ? exact_->refitPolicy() : policy_;
}

SurrogateStats BoundedGpSurrogate::stats() const
{
  SurrogateStats s = exact_ ? exact_->stats() : SurrogateStats();
  s.regime = regime();
  s.readings = table_.readings();
  s.rejected = rejected_;
  s.cells = static_cast<long>(table_.cells());
  if (!exact_)
  {
    s.rows = static_cast<long>(gp_.size());
    s.centres = static_cast<long>(centres_.size());
    s.lml_rows = lml_rows_;
    s.rebuilds = exact_rebuilds_ + rebuilds_;
  }
  return s;
}

SurrogateUpdate BoundedGpSurrogate::update(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                           const Eigen::VectorXd& noise_scale)
{
  if (X.rows() != y.size() || (noise_scale.size() != 0 && noise_scale.size() != y.size()) ||
      (X.rows() > 0 && X.cols() != prototype_.kernel().dimension()))
  {
    throw std::invalid_argument("BoundedGpSurrogate::update: " + std::to_string(X.rows()) + " x " +
                                std::to_string(X.cols()) + " feature rows, " + std::to_string(y.size()) +
                                " readings, " + std::to_string(noise_scale.size()) +
                                " noise scales (need equal counts and " +
                                std::to_string(prototype_.kernel().dimension()) + " columns)");
  }
  // Drop what cannot enter a model before the statistics see it (one NaN would poison every mean).
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < y.size(); ++i)
  {
    if (GpRegressor::validReading(X.row(i), y(i), noise_scale.size() ? noise_scale(i) : 1.0))
      keep.push_back(i);
    else
      ++rejected_;
  }
  const bool all = static_cast<Eigen::Index>(keep.size()) == y.size();
  Eigen::MatrixXd Xc = all ? X : Eigen::MatrixXd(static_cast<Eigen::Index>(keep.size()), X.cols());
  Eigen::VectorXd yc = all ? y : Eigen::VectorXd(Xc.rows());
  Eigen::VectorXd wc = noise_scale.size() && all ? noise_scale : Eigen::VectorXd::Ones(Xc.rows());
  if (!all)
  {
    for (Eigen::Index r = 0; r < Xc.rows(); ++r)
    {
      const Eigen::Index i = keep[static_cast<std::size_t>(r)];
      Xc.row(r) = X.row(i);
      yc(r) = y(i);
      wc(r) = noise_scale.size() ? noise_scale(i) : 1.0;
    }
  }
  SurrogateUpdate u;
  if (Xc.rows() == 0)
    return u;
  const std::vector<Eigen::Index> cell_of = table_.add(Xc, yc, wc);

  if (exact_ && table_.readings() <= params_.bounds.exact_max_readings)
    return exact_->update(Xc, yc, all ? noise_scale : wc);

  const bool switched = exact_ != nullptr;
  if (switched)
    switchToMerged();
  u.decision = policy_.next(lmlCells());
  auto t0 = Clock::now();
  if (u.decision.refit)
  {
    u.fit_failed = !refit(u.decision);
    if (u.fit_failed)
      policy_.countFailure();
    u.fit_ms = msSince(t0);
    t0 = Clock::now();
    rebuild(gp_.scaling());
    u.posterior_ms = msSince(t0);
    return u;
  }
  if (switched)
  {
    rebuild(gp_.scaling());  // every reading so far, with the exact model's hyperparameters and scaling
    u.posterior_ms = msSince(t0);
    return u;
  }
  // One row per cell this batch visited: the precision-weighted mean of its readings here (exact: rows at one
  // input merge without loss), appended to the rows of the last rebuild.
  std::unordered_map<Eigen::Index, Eigen::Index> slot;
  std::vector<Eigen::Index> order;
  std::vector<double> psum, pysum;
  for (Eigen::Index i = 0; i < yc.size(); ++i)
  {
    const Eigen::Index c = cell_of[static_cast<std::size_t>(i)];
    const auto [it, inserted] = slot.emplace(c, static_cast<Eigen::Index>(order.size()));
    if (inserted)
    {
      order.push_back(c);
      psum.push_back(0.0);
      pysum.push_back(0.0);
    }
    const std::size_t k = static_cast<std::size_t>(it->second);
    psum[k] += 1.0 / wc(i);
    pysum[k] += yc(i) / wc(i);
  }
  const Eigen::Index b = static_cast<Eigen::Index>(order.size());
  const Eigen::Index rebuild_rows = std::max<Eigen::Index>(
      std::min<Eigen::Index>(table_.cells(), params_.bounds.inducing_max), 1);
  if (gp_.size() + b > kCompactRatio * rebuild_rows)
  {
    rebuild(gp_.scaling());
    u.posterior_ms = msSince(t0);
    return u;
  }
  Eigen::MatrixXd Xb(b, Xc.cols());
  Eigen::VectorXd yb(b), wb(b);
  for (Eigen::Index r = 0; r < b; ++r)
  {
    Xb.row(r) = table_.feature(order[static_cast<std::size_t>(r)]);
    yb(r) = pysum[static_cast<std::size_t>(r)] / psum[static_cast<std::size_t>(r)];
    wb(r) = 1.0 / psum[static_cast<std::size_t>(r)];
  }
  gp_.addPoints(Xb, yb, wb);
  u.fit_ms = msSince(t0);
  t0 = Clock::now();
  cache_->append(gp_);
  u.posterior_ms = msSince(t0);
  return u;
}

void BoundedGpSurrogate::switchToMerged()
{
  gp_ = exact_->model();
  policy_ = exact_->refitPolicy();
  // Growth is counted in LML cells from now on (the last refit "was" at the cells seen so far).
  policy_.rebase(lmlCells());
  lml_rows_ = exact_->stats().lml_rows;
  exact_rebuilds_ = exact_->stats().rebuilds;
  exact_.reset();  // its n x |Q| posterior goes before the merged one is allocated
  const int capacity = static_cast<int>(kCompactRatio) * params_.bounds.inducing_max + 64;
  cache_ = std::make_unique<PosteriorCache>(query_, params_.with_variance, capacity);
}

long BoundedGpSurrogate::lmlCells() const
{
  return static_cast<long>(std::min<Eigen::Index>(table_.cells(), params_.refit.lml_max_cells));
}

std::vector<Eigen::Index> BoundedGpSurrogate::selectCells(Eigen::Index m, std::vector<Eigen::Index>* centre_of,
                                                          Eigen::VectorXd* cov_to_centre) const
{
  const Eigen::Index N = table_.cells();
  m = std::min(m, N);
  std::vector<Eigen::Index> by_value(static_cast<std::size_t>(N));
  std::iota(by_value.begin(), by_value.end(), Eigen::Index(0));
  std::stable_sort(by_value.begin(), by_value.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return table_.mean(a) > table_.mean(b); });
  const Eigen::MatrixXd F = table_.features();
  const Kernel& k = gp_.kernel();
  Eigen::VectorXd best = Eigen::VectorXd::Constant(N, -std::numeric_limits<double>::infinity());
  std::vector<Eigen::Index> owner(static_cast<std::size_t>(N), -1);
  std::vector<char> chosen(static_cast<std::size_t>(N), 0);
  std::vector<Eigen::Index> out;
  out.reserve(static_cast<std::size_t>(m));
  auto take = [&](Eigen::Index z) {
    chosen[static_cast<std::size_t>(z)] = 1;
    out.push_back(z);
    const Eigen::VectorXd col = k.cross(F, F.row(z));
    for (Eigen::Index c = 0; c < N; ++c)
      if (col(c) > best(c))
      {
        best(c) = col(c);
        owner[static_cast<std::size_t>(c)] = z;
      }
    owner[static_cast<std::size_t>(z)] = z;
  };
  const Eigen::Index top = (m + 1) / 2;
  for (Eigen::Index r = 0; r < top; ++r)
    take(by_value[static_cast<std::size_t>(r)]);
  while (static_cast<Eigen::Index>(out.size()) < m)
  {
    Eigen::Index far = -1;
    for (Eigen::Index c = 0; c < N; ++c)
      if (!chosen[static_cast<std::size_t>(c)] && (far < 0 || best(c) < best(far)))
        far = c;
    take(far);
  }
  if (centre_of)
    *centre_of = owner;
  if (cov_to_centre)
    *cov_to_centre = best;
  return out;
}

void BoundedGpSurrogate::rebuild(const TargetScaling& scaling)
{
  ++rebuilds_;
  const Eigen::Index N = table_.cells(), m = params_.bounds.inducing_max;
  const std::vector<Eigen::Index> every = table_.all();
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  ReplicateTerms rep = table_.replicates(every, scaling);
  if (N <= m)
  {
    centres_ = every;
    table_.rows(centres_, X, y, w);  // one row per cell: the exact GP on the readings
  }
  else
  {
    std::vector<Eigen::Index> owner;
    Eigen::VectorXd cov;
    centres_ = selectCells(m, &owner, &cov);
    std::unordered_map<Eigen::Index, Eigen::Index> row_of;
    for (std::size_t r = 0; r < centres_.size(); ++r)
      row_of.emplace(centres_[r], static_cast<Eigen::Index>(r));
    const Eigen::MatrixXd F = table_.features();
    const Eigen::VectorXd kdiag = gp_.kernel().diag(F);
    const Eigen::VectorXd prior = gp_.meanFunction().value(F, scaling);
    const double s2 = gp_.noiseVariance(), alpha = gp_.params().alpha;
    Eigen::VectorXd precision = Eigen::VectorXd::Zero(m), weighted = Eigen::VectorXd::Zero(m);
    for (Eigen::Index c = 0; c < N; ++c)
    {
      const Eigen::Index z = owner[static_cast<std::size_t>(c)];
      // The readings of c observe f(z) through f(c) - f(z), whose prior variance is the displacement noise.
      const double displacement = c == z ? 0.0 : std::max(0.0, kdiag(c) + kdiag(z) - 2.0 * cov(c));
      const double p = 1.0 / (s2 * table_.noiseScale(c) + alpha + displacement);
      const double r = (table_.mean(c) - scaling.offset) / scaling.scale - prior(c);
      const Eigen::Index row = row_of.at(z);
      precision(row) += p;
      weighted(row) += p * r;
    }
    const Eigen::Index M = static_cast<Eigen::Index>(centres_.size());
    X.resize(M, F.cols());
    y.resize(M);
    w.resize(M);
    for (Eigen::Index r = 0; r < M; ++r)
    {
      const Eigen::Index z = centres_[static_cast<std::size_t>(r)];
      X.row(r) = F.row(z);
      y(r) = scaling.offset + scaling.scale * (weighted(r) / precision(r) + prior(z));
      // GpRegressor adds alpha to s2 w itself.
      w(r) = std::max((1.0 / precision(r) - alpha) / s2, 1e-12);
    }
  }
  gp_.fit(X, y, w, rep);
  cache_->rebuild(gp_);
}

bool BoundedGpSurrogate::refit(const RefitDecision& d)
{
  const TargetScaling scaling = table_.scaling(gp_.params().standardize);
  const Eigen::Index lml_max = params_.refit.lml_max_cells;
  const std::vector<Eigen::Index> cells =
      table_.cells() <= lml_max ? table_.all() : selectCells(lml_max, nullptr, nullptr);
  Eigen::MatrixXd X;
  Eigen::VectorXd y, w;
  table_.rows(cells, X, y, w);
  const ReplicateTerms rep = table_.replicates(cells, scaling);
  lml_rows_ = X.rows();
  GpRegressor fitted = gp_;  // a warm refit starts from the current hyperparameters
  const bool ok = detail::refitHyperparameters(fitted, prototype_, d, params_.fit, rng_,
                                               [&](GpRegressor& g) { g.fit(X, y, w, rep); });
  gp_ = std::move(fitted);  // conditioned on the centre rows by the rebuild that follows
  return ok;
}

}  // namespace gp
}  // namespace active_jammer_localization
