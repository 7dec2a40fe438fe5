// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/constant_mean.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace gp
{
ConstantMean::ConstantMean(double c, double lower, double upper) : c_(c), lower_(lower), upper_(upper)
{
  if (!(lower <= c && c <= upper) || !std::isfinite(lower) || !std::isfinite(upper))
  {
    throw std::invalid_argument("ConstantMean: need finite lower <= c <= upper");
  }
}

Eigen::VectorXd ConstantMean::params() const
{
  return Eigen::VectorXd::Constant(1, c_);
}

void ConstantMean::setParams(const Eigen::VectorXd& params)
{
  if (params.size() != 1 || !std::isfinite(params(0)))
  {
    throw std::invalid_argument("ConstantMean: expected one finite parameter");
  }
  c_ = params(0);
}

Eigen::VectorXd ConstantMean::lowerBounds() const
{
  return Eigen::VectorXd::Constant(1, lower_);
}

Eigen::VectorXd ConstantMean::upperBounds() const
{
  return Eigen::VectorXd::Constant(1, upper_);
}

Eigen::VectorXd ConstantMean::value(const Eigen::MatrixXd& X, const TargetScaling&) const
{
  return Eigen::VectorXd::Constant(X.rows(), c_);
}

Eigen::MatrixXd ConstantMean::gradient(const Eigen::MatrixXd& X, const TargetScaling&) const
{
  return Eigen::MatrixXd::Ones(X.rows(), 1);
}

}  // namespace gp
}  // namespace active_jammer_localization
