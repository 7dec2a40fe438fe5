// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/se_ard_kernel.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dense_kernels.h"
#include "kernel_utils.h"

namespace active_jammer_localization
{
namespace gp
{
Eigen::VectorXd ComponentBounds::lower(int d) const
{
  return lengthscale_min.size() == d ? lengthscale_min : Eigen::VectorXd::Constant(d, lengthscale_min_all);
}

Eigen::VectorXd ComponentBounds::upper(int d) const
{
  return lengthscale_max.size() == d ? lengthscale_max : Eigen::VectorXd::Constant(d, lengthscale_max_all);
}

namespace
{
void buildBox(int d, const ComponentBounds& b, Eigen::VectorXd& lower, Eigen::VectorXd& upper, const char* who)
{
  const Eigen::VectorXd llo = b.lower(d), lhi = b.upper(d);
  if (!(b.variance_min > 0.0 && b.variance_max >= b.variance_min) || (llo.array() <= 0.0).any() ||
      (lhi.array() < llo.array()).any())
  {
    throw std::invalid_argument(std::string(who) + ": invalid bounds (need 0 < min <= max)");
  }
  lower.resize(d + 1);
  upper.resize(d + 1);
  lower(0) = std::log(b.variance_min);
  upper(0) = std::log(b.variance_max);
  lower.tail(d) = llo.array().log().matrix();
  upper.tail(d) = lhi.array().log().matrix();
}
}  // namespace

SeArdKernel::SeArdKernel(int dimension, double variance, double lengthscale, const ComponentBounds& bounds)
  : dim_(dimension), variance_(variance), lengthscales_(Eigen::VectorXd::Constant(std::max(dimension, 1), lengthscale))
{
  if (dimension < 1 || !(variance > 0.0) || !(lengthscale > 0.0))
  {
    throw std::invalid_argument("SeArdKernel: need dimension >= 1, variance > 0, lengthscale > 0");
  }
  buildBox(dim_, bounds, lower_, upper_, "SeArdKernel");
}

Eigen::VectorXd SeArdKernel::logParams() const
{
  return detail::ardLogParams(variance_, lengthscales_);
}

void SeArdKernel::setLogParams(const Eigen::VectorXd& log_params)
{
  detail::setArdLogParams(log_params, "SeArdKernel", variance_, lengthscales_);
}

std::vector<std::string> SeArdKernel::paramNames() const
{
  return detail::ardParamNames(dim_);
}

Eigen::MatrixXd SeArdKernel::cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const
{
  Eigen::MatrixXd K;
  if (detail::seCross(X1, X2, {{lengthscales_, variance_}}, K))
  {
    return K;
  }
  Eigen::MatrixXd R = detail::scaledSqDist(X1, X2, lengthscales_);
  R.array() = variance_ * (-0.5 * R.array()).exp();
  return R;
}

Eigen::VectorXd SeArdKernel::diag(const Eigen::MatrixXd& X) const
{
  return Eigen::VectorXd::Constant(X.rows(), variance_);
}

Eigen::MatrixXd SeArdKernel::gramFromSqDiff(const std::vector<Eigen::MatrixXd>& sq_diff) const
{
  Eigen::MatrixXd K = detail::scaledSqDist(sq_diff, lengthscales_);
  K.array() = variance_ * (-0.5 * K.array()).exp();
  return K;
}

Eigen::MatrixXd SeArdKernel::gramFromRows(const KernelWorkspace& ws) const
{
  Eigen::MatrixXd K;
  if (detail::seCross(ws.X, ws.X, {{lengthscales_, variance_}}, K))  // exactly symmetric: (a-b)^2 = (b-a)^2
  {
    return K;
  }
  return gramFromSqDiff(ws.sq_diff);
}

Eigen::VectorXd SeArdKernel::contractTerm(const std::vector<Eigen::MatrixXd>& sq_diff, const Eigen::MatrixXd& K,
                                          const Eigen::MatrixXd& W) const
{
  // dK/dlog s^2 = K, dK/dlog l_d = K .* D_d / l_d^2. W, K and D_d are symmetric and D_d vanishes on the diagonal,
  // so one pass over the strictly lower triangle gives every sum (a refit evaluates this hundreds of times).
  const Eigen::Index n = K.rows();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dim_ + 1);
  Eigen::VectorXd m(n);
  for (Eigen::Index j = 0; j + 1 < n; ++j)
  {
    const Eigen::Index r = n - j - 1;
    auto mj = m.head(r);
    mj = W.col(j).tail(r).cwiseProduct(K.col(j).tail(r));
    g(0) += mj.sum();
    for (int d = 0; d < dim_; ++d)
      g(d + 1) += mj.dot(sq_diff[static_cast<std::size_t>(d)].col(j).tail(r));
  }
  g *= 2.0;
  g(0) += W.diagonal().dot(K.diagonal());
  for (int d = 0; d < dim_; ++d)
    g(d + 1) /= lengthscales_(d) * lengthscales_(d);
  return g;
}

Eigen::MatrixXd SeArdKernel::gram(KernelWorkspace& ws) const
{
  ws.terms.assign(1, gramFromRows(ws));
  return ws.terms[0];
}

Eigen::VectorXd SeArdKernel::contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const
{
  if (ws.terms.size() != 1)
  {
    throw std::logic_error("SeArdKernel::contractGradient: call gram() first");
  }
  return contractTerm(ws.sq_diff, ws.terms[0], W);
}

SpectralFeatures SeArdKernel::spectralFeatures(int M, std::mt19937& rng) const
{
  SpectralFeatures f;
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 2.0 * M_PI);
  f.frequencies.resize(M, dim_);
  f.phases.resize(M);
  for (int j = 0; j < M; ++j)
  {
    for (int d = 0; d < dim_; ++d)
    {
      f.frequencies(j, d) = n01(rng) / lengthscales_(d);
    }
    f.phases(j) = u(rng);
  }
  f.amplitudes = Eigen::VectorXd::Constant(M, std::sqrt(variance_ / M));
  return f;
}

}  // namespace gp
}  // namespace active_jammer_localization
