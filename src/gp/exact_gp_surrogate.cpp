// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/exact_gp_surrogate.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <string>

#include "active_jammer_localization/gp/elapsed.h"
#include "refit_step.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
using Clock = std::chrono::steady_clock;

}  // namespace

ExactGpSurrogate::ExactGpSurrogate(GpRegressor prototype, Eigen::MatrixXd query, const SurrogateParams& params)
  : prototype_(std::move(prototype))
  , gp_(prototype_)
  , params_(params)
  , policy_(params.refit)
  , rng_(params.fit.seed)
  , cache_(std::move(query), params.with_variance, params.capacity)
{
}

SurrogateUpdate ExactGpSurrogate::update(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                         const Eigen::VectorXd& noise_scale)
{
  if (X.rows() != y.size() || (noise_scale.size() != 0 && noise_scale.size() != y.size()) ||
      (X.rows() > 0 && X.cols() != gp_.kernel().dimension()))
  {
    throw std::invalid_argument("ExactGpSurrogate::update: " + std::to_string(X.rows()) + " x " +
                                std::to_string(X.cols()) + " feature rows, " + std::to_string(y.size()) +
                                " readings, " + std::to_string(noise_scale.size()) +
                                " noise scales (need equal counts and " +
                                std::to_string(gp_.kernel().dimension()) + " columns)");
  }
  SurrogateUpdate u;
  if (X.rows() == 0)
    return u;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (!GpRegressor::validReading(X.row(i), y(i), noise_scale.size() ? noise_scale(i) : 1.0))
      ++rejected_;  // the regressor drops it
  u.decision = policy_.next(static_cast<long>(gp_.size() + X.rows()));
  auto t0 = Clock::now();
  if (u.decision.refit)
  {
    const Eigen::VectorXd w = noise_scale.size() != 0 ? noise_scale : Eigen::VectorXd::Ones(y.size());
    u.fit_failed = !refit(X, y, w, u.decision);
    lml_rows_ = gp_.size();
    if (u.fit_failed)
      policy_.countFailure();
    u.fit_ms = msSince(t0);
    t0 = Clock::now();
    cache_.rebuild(gp_);
  }
  else
  {
    gp_.addPoints(X, y, noise_scale);
    u.fit_ms = msSince(t0);
    t0 = Clock::now();
    cache_.append(gp_);
  }
  u.posterior_ms = msSince(t0);
  return u;
}

bool ExactGpSurrogate::refit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w,
                             const RefitDecision& d)
{
  const Eigen::Index n0 = gp_.size(), n = n0 + X.rows();
  Eigen::MatrixXd Xa(n, X.cols());
  Eigen::VectorXd ya(n), wa(n);
  Xa.topRows(n0) = gp_.X();
  Xa.bottomRows(X.rows()) = X;
  ya.head(n0) = gp_.y();
  ya.tail(y.size()) = y;
  wa.head(n0) = gp_.noiseScale();
  wa.tail(w.size()) = w;
  return detail::refitHyperparameters(gp_, prototype_, d, params_.fit, rng_,
                                      [&](GpRegressor& gp) { gp.fit(Xa, ya, wa); });
}

SurrogateStats ExactGpSurrogate::stats() const
{
  SurrogateStats s;
  s.readings = gp_.size();
  s.rejected = rejected_;
  s.rows = gp_.size();
  s.lml_rows = lml_rows_;
  s.rebuilds = cache_.rebuilds();
  return s;
}

}  // namespace gp
}  // namespace active_jammer_localization
