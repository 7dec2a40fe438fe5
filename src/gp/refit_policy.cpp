// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/refit_policy.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace gp
{
namespace
{
void require(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument(what);
}
}  // namespace

void RefitPolicy::validate(const RefitParams& p)
{
  require(p.refit_every >= 1, "refit_every must be >= 1");
  require(std::isfinite(p.refit_growth) && p.refit_growth >= 0.0, "refit_growth must be finite and >= 0");
  require(p.restarts >= 0 && p.warm_restarts >= 0, "restarts and warm_restarts must be >= 0");
  require(p.max_fit_iterations >= 1 && p.warm_max_fit_iterations >= 1,
          "max_fit_iterations and warm_max_fit_iterations must be >= 1");
  require(p.lml_max_cells >= 2, "lml_max_cells must be >= 2");
}

RefitPolicy::RefitPolicy(const RefitParams& params) : params_(params)
{
  validate(params_);
}

RefitDecision RefitPolicy::next(long n)
{
  const bool first = updates_ == 0;
  RefitDecision d;
  d.refit = first || updates_ - last_refit_update_ >= params_.refit_every ||
            (params_.refit_growth > 0.0 &&
             static_cast<double>(n) >= (1.0 + params_.refit_growth) * static_cast<double>(last_refit_n_));
  if (d.refit)
  {
    d.cold = first || params_.refit_cold;
    d.restarts = d.cold ? params_.restarts : params_.warm_restarts;
    d.max_iterations = d.cold ? params_.max_fit_iterations : params_.warm_max_fit_iterations;
    last_refit_update_ = updates_;
    last_refit_n_ = n;
    ++refits_;
  }
  ++updates_;
  return d;
}

}  // namespace gp
}  // namespace active_jammer_localization
