// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/zero_mean.h"

#include <stdexcept>

namespace active_jammer_localization
{
namespace gp
{
void ZeroMean::setParams(const Eigen::VectorXd& params)
{
  if (params.size() != 0)
  {
    throw std::invalid_argument("ZeroMean: has no parameters");
  }
}

Eigen::VectorXd ZeroMean::value(const Eigen::MatrixXd& X, const TargetScaling&) const
{
  return Eigen::VectorXd::Zero(X.rows());
}

Eigen::MatrixXd ZeroMean::gradient(const Eigen::MatrixXd& X, const TargetScaling&) const
{
  return Eigen::MatrixXd::Zero(X.rows(), 0);
}

}  // namespace gp
}  // namespace active_jammer_localization
