// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/sequential_gp.h"

#include <algorithm>
#include <cmath>

namespace active_jammer_localization
{
namespace gp
{
SequentialGp::SequentialGp(GpRegressor prototype, const FitParams& params)
  : gp_(std::move(prototype)), params_(params), fitter_(params), rng_(params.seed)
{
}

double SequentialGp::rawLml(const GpRegressor& gp)
{
  return gp.logMarginalLikelihood() - static_cast<double>(gp.size()) * std::log(gp.scaling().scale);
}

FitResult SequentialGp::initialize(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale)
{
  updates_ = 0;
  gp_.fit(X, y, noise_scale);
  ++refits_;
  return fitter_.fit(gp_, params_.restarts, rng_);
}

FitResult SequentialGp::add(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale)
{
  ++updates_;
  const bool refit = params_.refit_every > 0 && updates_ % params_.refit_every == 0;
  if (!refit && gp_.size() >= params_.min_points)
  {
    gp_.addPoints(X, y, noise_scale);
    return FitResult{false, gp_.logMarginalLikelihood(), 0, 0, 0, gp_.hyperparameters()};
  }
  if (gp_.size() < params_.min_points)
  {
    gp_.addPoints(X, y, noise_scale);
    ++refits_;
    ++adopted_refits_;
    return fitter_.fit(gp_, params_.warm_restarts, rng_);
  }
  // Refit a copy on all data (new scaling, warm start from the current optimum).
  GpRegressor candidate(gp_);
  Eigen::MatrixXd Xa(gp_.size() + X.rows(), gp_.kernel().dimension());
  Xa << gp_.X(), X;
  Eigen::VectorXd ya(gp_.size() + y.size());
  ya << gp_.y(), y;
  Eigen::VectorXd wa(ya.size());
  wa << gp_.noiseScale(), (noise_scale.size() ? noise_scale : Eigen::VectorXd::Ones(y.size()));
  candidate.fit(Xa, ya, wa);
  FitResult result = fitter_.fit(candidate, params_.warm_restarts, rng_);
  ++refits_;
  gp_.addPoints(X, y, noise_scale);
  if (candidate.size() != gp_.size() || rawLml(candidate) - rawLml(gp_) >= params_.min_lml_gain ||
      !std::isfinite(rawLml(gp_)))
  {
    gp_ = std::move(candidate);
    ++adopted_refits_;
  }
  return result;
}

}  // namespace gp
}  // namespace active_jammer_localization
