// SPDX-License-Identifier: BSD-3-Clause
#include "refit_step.h"

#include <algorithm>
#include <exception>

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
bool refitHyperparameters(GpRegressor& gp, const GpRegressor& prototype, const RefitDecision& d, const FitParams& fit,
                          std::mt19937& rng, const std::function<void(GpRegressor&)>& condition)
{
  const Eigen::VectorXd previous = gp.hyperparameters();
  try
  {
    if (d.cold)
      gp = prototype;
    condition(gp);
    FitParams f = fit;
    f.max_iterations = d.max_iterations;
    const FitResult res = HyperparameterFitter(f).fit(gp, d.restarts, rng);
    const bool skipped = gp.size() < std::max(f.min_points, 1) || gp.numHyperparameters() == 0;
    return res.optimized || skipped;
  }
  catch (const std::exception&)
  {
    // Counted by the caller; fall back to the last hyperparameters on the new data.
    gp = prototype;
    if (previous.size() == gp.numHyperparameters())
      gp.setHyperparameters(previous);
    condition(gp);
    return false;
  }
}

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization
