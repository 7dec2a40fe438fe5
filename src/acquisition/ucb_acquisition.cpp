// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/ucb_acquisition.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace acquisition
{
UcbAcquisition::UcbAcquisition(double kappa) : kappa_(kappa)
{
  if (!std::isfinite(kappa) || kappa < 0.0)
  {
    throw std::invalid_argument("UcbAcquisition: kappa must be finite and >= 0");
  }
}

Eigen::VectorXd UcbAcquisition::evaluate(const gp::GpRegressor&, const Eigen::MatrixXd& query,
                                         const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance);
  return (mean.array() + kappa_ * variance.array().max(0.0).sqrt()).matrix();
}

}  // namespace acquisition
}  // namespace active_jammer_localization
