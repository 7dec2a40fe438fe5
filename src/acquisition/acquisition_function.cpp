// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/acquisition_function.h"

#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace acquisition
{
Eigen::VectorXd AcquisitionFunction::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query)
{
  Eigen::VectorXd mean, variance;
  gp.predict(query, mean, variance);
  return evaluate(gp, query, mean, variance);
}

void AcquisitionFunction::checkSizes(const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                                     const Eigen::VectorXd& variance) const
{
  if (mean.size() != query.rows() || variance.size() != query.rows())
  {
    throw std::invalid_argument("acquisition '" + name() + "': mean/variance sizes (" +
                                std::to_string(mean.size()) + ", " + std::to_string(variance.size()) +
                                ") differ from the " + std::to_string(query.rows()) + " query rows");
  }
}

}  // namespace acquisition
}  // namespace active_jammer_localization
