// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/improvement_acquisition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace acquisition
{
ImprovementAcquisition::ImprovementAcquisition(double xi_db, const char* who) : xi_(xi_db)
{
  if (!std::isfinite(xi_db))
  {
    throw std::invalid_argument(std::string(who) + ": xi must be finite");
  }
}

Eigen::VectorXd ImprovementAcquisition::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                                 const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance);
  const double best = gp.size() ? gp.bestObserved() + xi_ : mean.maxCoeff();
  Eigen::VectorXd out(mean.size());
  for (Eigen::Index i = 0; i < mean.size(); ++i)
  {
    out(i) = value(mean(i) - best, std::sqrt(std::max(variance(i), 0.0)));
  }
  return out;
}

bool ImprovementAcquisition::noSpread(double d, double sigma)
{
  return sigma <= 1e-12 * std::max(1.0, std::abs(d));
}

double ImprovementAcquisition::normalCdf(double z)
{
  constexpr double kInvSqrt2 = 0.70710678118654752440;
  return 0.5 * std::erfc(-z * kInvSqrt2);
}

}  // namespace acquisition
}  // namespace active_jammer_localization
