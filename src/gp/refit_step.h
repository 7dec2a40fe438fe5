// SPDX-License-Identifier: BSD-3-Clause
// Private: the one hyperparameter refit of the surrogates (ExactGpSurrogate, BoundedGpSurrogate), not installed.
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_STEP_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_STEP_H

#include <functional>
#include <random>

#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/refit_policy.h"

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
/**
 * @brief One refit as the policy decided it: cold (gp = prototype first) or warm (from gp's hyperparameters),
 *        condition(gp) puts the data in, then L-BFGS-B with d.restarts restarts and d.max_iterations iterations.
 *        When the fit throws, gp is the prototype with the previous hyperparameters on the data.
 * @return false when the fit failed (every start failed, or it threw); too few readings to optimise is no failure
 */
bool refitHyperparameters(GpRegressor& gp, const GpRegressor& prototype, const RefitDecision& d, const FitParams& fit,
                          std::mt19937& rng, const std::function<void(GpRegressor&)>& condition);

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_STEP_H
