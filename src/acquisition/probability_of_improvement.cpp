// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/probability_of_improvement.h"

#include "improvement.h"

namespace active_jammer_localization
{
namespace acquisition
{
ProbabilityOfImprovement::ProbabilityOfImprovement(double xi_db)
  : xi_(detail::finiteXi(xi_db, "ProbabilityOfImprovement"))
{
}

Eigen::VectorXd ProbabilityOfImprovement::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                                   const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance);
  return detail::improvementMap(gp, mean, variance, xi_, [](double d, double sd) {
    return detail::noSpread(d, sd) ? (d > 0.0 ? 1.0 : 0.0) : detail::normalCdf(d / sd);
  });
}

}  // namespace acquisition
}  // namespace active_jammer_localization
