// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/hyperparameter_fitter.h"

#include <cmath>
#include <exception>
#include <limits>

#include <LBFGSB.h>

namespace active_jammer_localization
{
namespace gp
{
namespace
{
/** @brief -LML objective for LBFGSpp; remembers the best finite point it has seen (line searches may throw). */
struct NegativeLml
{
  GpRegressor* gp = nullptr;
  int evaluations = 0;
  double best_f = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad)
  {
    ++evaluations;
    Eigen::VectorXd g;
    const double lml = gp->lmlAndGradient(x, &g);
    if (!std::isfinite(lml) || !g.allFinite())
    {
      // Not factorisable here: a large value with a gradient pointing back makes the line search shrink the step.
      grad.setZero(x.size());
      return 1e30;
    }
    grad = -g;
    if (-lml < best_f)
    {
      best_f = -lml;
      best_x = x;
    }
    return -lml;
  }
};
}  // namespace

FitResult HyperparameterFitter::fit(GpRegressor& gp, int restarts, std::mt19937& rng) const
{
  FitResult result;
  result.hyperparameters = gp.hyperparameters();
  result.lml = gp.logMarginalLikelihood();
  if (gp.size() < std::max(params_.min_points, 1) || gp.numHyperparameters() == 0)
  {
    return result;
  }
  const Eigen::VectorXd lb = gp.lowerBounds(), ub = gp.upperBounds();
  std::vector<Eigen::VectorXd> starts{gp.hyperparameters().cwiseMax(lb).cwiseMin(ub)};
  for (const Eigen::VectorXd& s : gp.sampleHyperparameters(std::max(restarts, 0), rng))
  {
    starts.push_back(s.cwiseMax(lb).cwiseMin(ub));
  }

  LBFGSpp::LBFGSBParam<double> param;
  param.epsilon = params_.gradient_tolerance;
  param.epsilon_rel = 0.0;
  param.max_iterations = params_.max_iterations;
  param.max_linesearch = 40;
  param.delta = 1e-10;
  LBFGSpp::LBFGSBSolver<double> solver(param);

  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_h;
  for (const Eigen::VectorXd& start : starts)
  {
    ++result.starts;
    NegativeLml objective;
    objective.gp = &gp;
    Eigen::VectorXd x = start;
    double fx = 0.0;
    try
    {
      solver.minimize(objective, x, fx, lb, ub);
    }
    catch (const std::exception&)
    {
      // Line-search failure near the optimum or at a non-factorisable point: keep the best point seen.
    }
    result.evaluations += objective.evaluations;
    if (objective.best_x.size() == 0)
    {
      ++result.failed_starts;
      continue;
    }
    if (-objective.best_f > best)
    {
      best = -objective.best_f;
      best_h = objective.best_x;
    }
  }
  if (best_h.size() == 0)
  {
    return result;  // every start failed: hyperparameters unchanged
  }
  gp.setHyperparameters(best_h);
  result.optimized = true;
  result.lml = gp.logMarginalLikelihood();
  result.hyperparameters = gp.hyperparameters();
  return result;
}

FitResult HyperparameterFitter::fit(GpRegressor& gp)
{
  return fit(gp, params_.restarts, rng_);
}

}  // namespace gp
}  // namespace active_jammer_localization
