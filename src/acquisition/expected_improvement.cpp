// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/expected_improvement.h"

#include "improvement.h"

namespace active_jammer_localization
{
namespace acquisition
{
ExpectedImprovement::ExpectedImprovement(double xi_db) : xi_(detail::finiteXi(xi_db, "ExpectedImprovement"))
{
}

Eigen::VectorXd ExpectedImprovement::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                              const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance);
  return detail::improvementMap(gp, mean, variance, xi_, [](double d, double sd) {
    if (detail::noSpread(d, sd))
    {
      return std::max(d, 0.0);
    }
    const double z = d / sd;
    return d * detail::normalCdf(z) + sd * detail::kInvSqrt2Pi * std::exp(-0.5 * z * z);
  });
}

}  // namespace acquisition
}  // namespace active_jammer_localization
