// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/posterior_cache.h"

#include <algorithm>
#include <stdexcept>

#include "dense_kernels.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
constexpr Eigen::Index kChunk = 2048;  // query columns per block
}

PosteriorCache::PosteriorCache(Eigen::MatrixXd query) : query_(std::move(query))
{
}

bool PosteriorCache::update(const GpRegressor& gp)
{
  if (query_.rows() > 0 && query_.cols() != gp.kernel().dimension())
  {
    throw std::invalid_argument("PosteriorCache: query rows have " + std::to_string(query_.cols()) +
                                " columns, the kernel expects " + std::to_string(gp.kernel().dimension()));
  }
  const Eigen::Index n = gp.size();
  if (gp.factorVersion() == version_ && rows_ >= 0 && n >= rows_)
  {
    if (n > rows_)
    {
      extend(gp, rows_);
    }
    ++incremental_updates_;
    finish(gp);
    return true;
  }
  full(gp);
  ++full_updates_;
  finish(gp);
  return false;
}

void PosteriorCache::full(const GpRegressor& gp)
{
  const Eigen::Index n = gp.size(), m = query_.rows();
  prior_var_ = gp.kernel().diag(query_);
  prior_mean_ = gp.meanFunction().value(query_, gp.scaling());
  V_.resize(n, m);
  if (n > 0)
  {
    const Eigen::MatrixXd Linv = detail::lowerInverse(gp.choleskyFactor());
    Eigen::MatrixXd Vc;
    for (Eigen::Index start = 0; start < m; start += kChunk)
    {
      const Eigen::Index c = std::min(kChunk, m - start);
      const Eigen::MatrixXd K = gp.kernel().cross(gp.X(), query_.middleRows(start, c));  // n x c
      detail::multiply(Linv, detail::Shape::kLower, K, Vc);
      V_.middleCols(start, c) = Vc;
    }
  }
  explained_ = V_.colwise().squaredNorm().transpose();
  if (n == 0)
  {
    explained_ = Eigen::VectorXd::Zero(m);
  }
  version_ = gp.factorVersion();
  rows_ = n;
}

void PosteriorCache::extend(const GpRegressor& gp, Eigen::Index n_old)
{
  const Eigen::Index n = gp.size(), b = n - n_old, m = query_.rows();
  const Eigen::MatrixXd& L = gp.choleskyFactor();
  const Eigen::MatrixXd L21 = L.block(n_old, 0, b, n_old);
  const Eigen::MatrixXd L22 = L.block(n_old, n_old, b, b);
  Eigen::MatrixXd Vn(b, m);
  for (Eigen::Index start = 0; start < m; start += kChunk)
  {
    const Eigen::Index c = std::min(kChunk, m - start);
    // New rows: L22^-1 (K(X_new, Q) - L21 V_old).
    Eigen::MatrixXd K = gp.kernel().cross(gp.X().bottomRows(b), query_.middleRows(start, c));  // b x c
    K.noalias() -= L21 * V_.middleCols(start, c);
    L22.triangularView<Eigen::Lower>().solveInPlace(K);
    Vn.middleCols(start, c) = K;
  }
  V_.conservativeResize(n, Eigen::NoChange);
  V_.bottomRows(b) = Vn;
  explained_ += Vn.colwise().squaredNorm().transpose();
  rows_ = n;
}

void PosteriorCache::finish(const GpRegressor& gp)
{
  const double s = gp.scaling().scale;
  Eigen::VectorXd mu = prior_mean_;
  if (rows_ > 0)
  {
    mu.noalias() += V_.transpose() * gp.whitenedResidual();
  }
  mean_ = (gp.scaling().offset + s * mu.array()).matrix();
  variance_ = (s * s * (prior_var_ - explained_).array().max(0.0)).matrix();
}

}  // namespace gp
}  // namespace active_jammer_localization
