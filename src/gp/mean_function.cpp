// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/mean_function.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace gp
{
std::vector<Eigen::VectorXd> MeanFunction::startPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int count,
                                                       std::mt19937& rng) const
{
  (void)X;
  (void)y;
  const Eigen::VectorXd lo = lowerBounds(), hi = upperBounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> starts;
  for (int i = 0; i < count; ++i)
  {
    Eigen::VectorXd p(lo.size());
    for (Eigen::Index k = 0; k < p.size(); ++k)
    {
      p(k) = lo(k) + (hi(k) - lo(k)) * u(rng);
    }
    starts.push_back(p);
  }
  return starts;
}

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
