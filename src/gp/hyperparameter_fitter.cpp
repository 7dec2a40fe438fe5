// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/hyperparameter_fitter.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include <nlopt.h>

#if AJL_HAVE_LBFGSPP
#include <LBFGSB.h>
#endif

namespace active_jammer_localization
{
namespace gp
{
namespace
{
/** @brief -LML objective; remembers the best finite point it has seen (line searches may throw). */
struct NegativeLml
{
  GpRegressor* gp = nullptr;
  int evaluations = 0;
  bool last_finite = false;  //!< whether the last evaluated point was factorisable
  double best_f = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad)
  {
    ++evaluations;
    Eigen::VectorXd g;
    const double lml = gp->lmlAndGradient(x, &g);
    last_finite = std::isfinite(lml) && g.allFinite();
    if (!last_finite)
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

/** @brief One bounded minimisation from x; the result is what `objective` remembers, not x. */
class BoxMinimiser
{
public:
  virtual ~BoxMinimiser() = default;
  virtual void minimise(NegativeLml& objective, const Eigen::VectorXd& x0, const Eigen::VectorXd& lb,
                        const Eigen::VectorXd& ub) = 0;
};

#if AJL_HAVE_LBFGSPP
class LbfgsppMinimiser : public BoxMinimiser
{
public:
  explicit LbfgsppMinimiser(const FitParams& p) : param_(makeParam(p)), solver_(param_) {}

  void minimise(NegativeLml& objective, const Eigen::VectorXd& x0, const Eigen::VectorXd& lb,
                const Eigen::VectorXd& ub) override
  {
    Eigen::VectorXd x = x0;
    double fx = 0.0;
    try
    {
      solver_.minimize(objective, x, fx, lb, ub);
    }
    catch (const std::exception&)
    {
      // Line-search failure near the optimum or at a non-factorisable point: keep the best point seen.
    }
  }

private:
  static LBFGSpp::LBFGSBParam<double> makeParam(const FitParams& p)
  {
    LBFGSpp::LBFGSBParam<double> param;
    param.epsilon = p.gradient_tolerance;
    param.epsilon_rel = 0.0;
    param.max_iterations = p.max_iterations;
    param.max_linesearch = 40;
    param.delta = 1e-10;
    return param;
  }

  LBFGSpp::LBFGSBParam<double> param_;  // before solver_: the solver keeps a reference to it
  LBFGSpp::LBFGSBSolver<double> solver_;
};
#endif

/**
 * NLopt's L-BFGS (Luksan's bounded variable-metric code) with LBFGSpp's stopping rule: the objective stops the
 * run at the first factorisable point whose projected gradient ||P(x - g) - x||_inf is below the tolerance.
 */
class NloptMinimiser : public BoxMinimiser
{
public:
  explicit NloptMinimiser(const FitParams& p) : params_(p) {}

  void minimise(NegativeLml& objective, const Eigen::VectorXd& x0, const Eigen::VectorXd& lb,
                const Eigen::VectorXd& ub) override
  {
    const auto n = static_cast<unsigned>(x0.size());
    std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> opt(nlopt_create(NLOPT_LD_LBFGS, n), nlopt_destroy);
    if (!opt)
    {
      return;  // out of memory: a failed start
    }
    Context ctx{&objective, opt.get(), &lb, &ub, params_.gradient_tolerance};
    nlopt_set_lower_bounds(opt.get(), lb.data());
    nlopt_set_upper_bounds(opt.get(), ub.data());
    nlopt_set_min_objective(opt.get(), &NloptMinimiser::evaluate, &ctx);
    // Evaluations, not iterations: LBFGSpp takes about one per iteration, line searches add a few.
    nlopt_set_maxeval(opt.get(), 2 * std::max(params_.max_iterations, 1));
    nlopt_set_vector_storage(opt.get(), 6);  // LBFGSpp's default history length m
    Eigen::VectorXd x = x0;
    double fx = 0.0;
    // Every return code (success, forced stop, roundoff, maxeval) leaves the best point seen in `objective`.
    nlopt_optimize(opt.get(), x.data(), &fx);
  }

private:
  struct Context
  {
    NegativeLml* objective;
    nlopt_opt opt;
    const Eigen::VectorXd* lb;
    const Eigen::VectorXd* ub;
    double gradient_tolerance;
  };

  static double evaluate(unsigned n, const double* x, double* grad, void* data)
  {
    auto* ctx = static_cast<Context*>(data);
    const Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, n);
    Eigen::VectorXd g;
    double f = 0.0;
    try
    {
      f = (*ctx->objective)(xv, g);
    }
    catch (const std::exception&)
    {
      // An exception must not cross NLopt's C frames: end this start, the best point seen stays.
      nlopt_force_stop(ctx->opt);
      g.setZero(n);
      f = 1e30;
    }
    if (grad != nullptr)
    {
      Eigen::Map<Eigen::VectorXd>(grad, n) = g;
    }
    if (ctx->objective->last_finite &&
        ((xv - g).cwiseMax(*ctx->lb).cwiseMin(*ctx->ub) - xv).cwiseAbs().maxCoeff() <= ctx->gradient_tolerance)
    {
      nlopt_force_stop(ctx->opt);
    }
    return f;
  }

  FitParams params_;
};

std::unique_ptr<BoxMinimiser> makeMinimiser(const FitParams& p)
{
#if AJL_HAVE_LBFGSPP
  if (p.backend == FitBackend::kLbfgspp)
  {
    return std::make_unique<LbfgsppMinimiser>(p);
  }
#endif
  return std::make_unique<NloptMinimiser>(p);
}
}  // namespace

FitBackend defaultFitBackend()
{
#if AJL_HAVE_LBFGSPP
  return FitBackend::kLbfgspp;
#else
  return FitBackend::kNlopt;
#endif
}

std::vector<FitBackend> availableFitBackends()
{
#if AJL_HAVE_LBFGSPP
  return {FitBackend::kLbfgspp, FitBackend::kNlopt};
#else
  return {FitBackend::kNlopt};
#endif
}

std::string toString(FitBackend backend)
{
  return backend == FitBackend::kLbfgspp ? "lbfgspp" : "nlopt";
}

HyperparameterFitter::HyperparameterFitter(const FitParams& params) : params_(params), rng_(params.seed)
{
  const std::vector<FitBackend> available = availableFitBackends();
  if (std::find(available.begin(), available.end(), params.backend) == available.end())
  {
    throw std::invalid_argument("HyperparameterFitter: optimiser '" + toString(params.backend) +
                                "' is not compiled into this build (LBFGSpp not found or AJL_USE_LBFGSPP=OFF)");
  }
}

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

  const std::unique_ptr<BoxMinimiser> minimiser = makeMinimiser(params_);
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_h;
  for (const Eigen::VectorXd& start : starts)
  {
    ++result.starts;
    NegativeLml objective;
    objective.gp = &gp;
    minimiser->minimise(objective, start, lb, ub);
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
