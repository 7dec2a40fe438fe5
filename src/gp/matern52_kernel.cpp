// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/matern52_kernel.h"

#include <cmath>
#include <stdexcept>

#include "kernel_utils.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
constexpr double kSqrt5 = 2.23606797749978969641;
}

Matern52Kernel::Matern52Kernel(int dimension, double variance, double lengthscale, const ComponentBounds& bounds)
  : dim_(dimension), variance_(variance), lengthscales_(Eigen::VectorXd::Constant(std::max(dimension, 1), lengthscale))
{
  if (dimension < 1 || !(variance > 0.0) || !(lengthscale > 0.0))
  {
    throw std::invalid_argument("Matern52Kernel: need dimension >= 1, variance > 0, lengthscale > 0");
  }
  // Same box layout as SE-ARD.
  const SeArdKernel box(dimension, variance, lengthscale, bounds);
  lower_ = box.lowerBounds();
  upper_ = box.upperBounds();
}

Eigen::VectorXd Matern52Kernel::logParams() const
{
  return detail::ardLogParams(variance_, lengthscales_);
}

void Matern52Kernel::setLogParams(const Eigen::VectorXd& log_params)
{
  detail::setArdLogParams(log_params, "Matern52Kernel", variance_, lengthscales_);
}

std::vector<std::string> Matern52Kernel::paramNames() const
{
  return detail::ardParamNames(dim_);
}

Eigen::MatrixXd Matern52Kernel::cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const
{
  Eigen::MatrixXd R = detail::scaledSqDist(X1, X2, lengthscales_);
  const Eigen::ArrayXXd r = R.array().sqrt();
  R.array() = variance_ * (1.0 + kSqrt5 * r + (5.0 / 3.0) * R.array()) * (-kSqrt5 * r).exp();
  return R;
}

Eigen::VectorXd Matern52Kernel::diag(const Eigen::MatrixXd& X) const
{
  return Eigen::VectorXd::Constant(X.rows(), variance_);
}

Eigen::MatrixXd Matern52Kernel::gram(KernelWorkspace& ws) const
{
  const Eigen::MatrixXd R = detail::scaledSqDist(ws.sq_diff, lengthscales_);
  const Eigen::ArrayXXd r = R.array().sqrt();
  const Eigen::ArrayXXd e = (-kSqrt5 * r).exp();
  ws.terms.resize(2);
  ws.terms[0] = (variance_ * (1.0 + kSqrt5 * r + (5.0 / 3.0) * R.array()) * e).matrix();
  // dk/dlog l_d = s^2 (5/3) (1 + sqrt5 r) exp(-sqrt5 r) D_d / l_d^2
  ws.terms[1] = (variance_ * (5.0 / 3.0) * (1.0 + kSqrt5 * r) * e).matrix();
  return ws.terms[0];
}

Eigen::VectorXd Matern52Kernel::contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const
{
  if (ws.terms.size() != 2)
  {
    throw std::logic_error("Matern52Kernel::contractGradient: call gram() first");
  }
  Eigen::VectorXd g(dim_ + 1);
  g(0) = W.cwiseProduct(ws.terms[0]).sum();
  const Eigen::MatrixXd M = W.cwiseProduct(ws.terms[1]);
  for (int d = 0; d < dim_; ++d)
  {
    g(d + 1) = M.cwiseProduct(ws.sq_diff[static_cast<std::size_t>(d)]).sum() / (lengthscales_(d) * lengthscales_(d));
  }
  return g;
}

SpectralFeatures Matern52Kernel::spectralFeatures(int M, std::mt19937& rng) const
{
  // Spectral density of Matern nu: multivariate Student t with 2 nu = 5 degrees of freedom, scale 1 / l.
  SpectralFeatures f;
  std::normal_distribution<double> n01(0.0, 1.0);
  std::chi_squared_distribution<double> chi2(5.0);
  std::uniform_real_distribution<double> u(0.0, 2.0 * M_PI);
  f.frequencies.resize(M, dim_);
  f.phases.resize(M);
  for (int j = 0; j < M; ++j)
  {
    const double s = std::sqrt(chi2(rng) / 5.0);
    for (int d = 0; d < dim_; ++d)
    {
      f.frequencies(j, d) = n01(rng) / (lengthscales_(d) * s);
    }
    f.phases(j) = u(rng);
  }
  f.amplitudes = Eigen::VectorXd::Constant(M, std::sqrt(variance_ / M));
  return f;
}

}  // namespace gp
}  // namespace active_jammer_localization
