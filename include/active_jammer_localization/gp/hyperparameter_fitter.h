// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_HYPERPARAMETER_FITTER_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_HYPERPARAMETER_FITTER_H

#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Box-constrained quasi-Newton optimiser behind HyperparameterFitter.
 *
 * kLbfgspp is LBFGSpp's L-BFGS-B (header-only, no rosdep key: compiled in only where CMake finds it and
 * AJL_USE_LBFGSPP is on); kNlopt is NLopt's L-BFGS (NLOPT_LD_LBFGS, rosdep key libnlopt-dev), always there.
 */
enum class FitBackend
{
  kLbfgspp,
  kNlopt,
};

/** @brief LBFGSpp when this build has it (the results of docs/RESULTS.md), else NLopt. */
FitBackend defaultFitBackend();
/** @brief The backends compiled into this build, the default first. */
std::vector<FitBackend> availableFitBackends();
/** @brief "lbfgspp" or "nlopt". */
std::string toString(FitBackend backend);

/** @brief Settings of the LML maximisation (the optimiser only; when to refit is RefitPolicy's). Defaults in
 *         brackets. */
struct FitParams
{
  FitBackend backend = defaultFitBackend();  //!< optimiser; one this build lacks is refused by the fitter [default]
  int restarts = 3;            //!< random restarts on top of the warm start, for fit(gp) [3]
  unsigned int seed = 1;       //!< seed of the restart generator of fit(gp) [1]
  int max_iterations = 100;    //!< quasi-Newton iterations per start (NLopt: 2x as many evaluations) [100]
  double gradient_tolerance = 1e-5;  //!< projected-gradient tolerance, relative [1e-5]
  int min_points = 2;          //!< fewer readings: no optimisation (hyperparameters kept) [2]
};

struct FitResult
{
  bool optimized = false;      //!< false if skipped (too few points) or every start failed
  double lml = 0.0;            //!< LML reached (standardised targets)
  int starts = 0;
  int failed_starts = 0;       //!< starts that threw / ended non-finite (logged here, not fatal)
  int evaluations = 0;         //!< LML+gradient evaluations, all starts
  Eigen::VectorXd hyperparameters;
};

/**
 * @brief Maximises the LML of a GpRegressor over its hyperparameter box with a bounded quasi-Newton method
 *        (FitParams::backend), from the current hyperparameters (warm start) plus `restarts` seeded random
 *        starts; the best optimum is kept and the regressor is left conditioned on it.
 */
class HyperparameterFitter
{
public:
  /** @throw std::invalid_argument if params.backend is not compiled into this build. */
  explicit HyperparameterFitter(const FitParams& params = FitParams());

  /** @brief Optimise with `restarts` random starts drawn from rng. */
  FitResult fit(GpRegressor& gp, int restarts, std::mt19937& rng) const;
  /** @brief Optimise with params().restarts starts drawn from the fitter's own seeded generator. */
  FitResult fit(GpRegressor& gp);

  const FitParams& params() const { return params_; }

private:
  FitParams params_;
  std::mt19937 rng_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_HYPERPARAMETER_FITTER_H
