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
  W_.resize(m, std::max<Eigen::Index>(2 * n, 16));
  explained_ = Eigen::VectorXd::Zero(m);
  mu_ = Eigen::VectorXd::Zero(m);
  if (n > 0)
  {
    const Eigen::MatrixXd Linv = detail::lowerInverse(gp.choleskyFactor());
    Eigen::MatrixXd Vc;
    for (Eigen::Index start = 0; start < m; start += kChunk)
    {
      const Eigen::Index c = std::min(kChunk, m - start);
      const Eigen::MatrixXd K = gp.kernel().cross(gp.X(), query_.middleRows(start, c));  // n x c
      detail::multiply(Linv, detail::Shape::kLower, K, Vc);                             // L^-1 K(X, Q)
      W_.block(start, 0, c, n) = Vc.transpose();
      explained_.segment(start, c) = Vc.colwise().squaredNorm().transpose();
      mu_.segment(start, c).noalias() = Vc.transpose() * gp.whitenedResidual();
    }
  }
  version_ = gp.factorVersion();
  rows_ = n;
}

void PosteriorCache::extend(const GpRegressor& gp, Eigen::Index n_old)
{
  const Eigen::Index n = gp.size(), b = n - n_old;
  const Eigen::MatrixXd& L = gp.choleskyFactor();
  const Eigen::MatrixXd L21 = L.block(n_old, 0, b, n_old);
  const Eigen::MatrixXd L22 = L.block(n_old, n_old, b, b);
  if (n > W_.cols())
  {
    W_.conservativeResize(Eigen::NoChange, 2 * n);  // amortised growth
  }
  // New columns: (K(Q, X_new) - W_old L21^T) L22^-T.
  Eigen::MatrixXd Kn = gp.kernel().cross(query_, gp.X().bottomRows(b));  // |Q| x b
  Kn.noalias() -= W_.leftCols(n_old) * L21.transpose();
  const Eigen::MatrixXd L22t = L22.transpose();
  L22t.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(Kn);  // Kn <- Kn L22^-T
  W_.middleCols(n_old, b) = Kn;
  explained_ += Kn.rowwise().squaredNorm();
  // The first n_old entries of v = L^-1 r are unchanged by addPoints().
  mu_.noalias() += Kn * gp.whitenedResidual().tail(b);
  rows_ = n;
}

void PosteriorCache::finish(const GpRegressor& gp)
{
  const double s = gp.scaling().scale;
  mean_ = (gp.scaling().offset + s * (prior_mean_ + mu_).array()).matrix();
  variance_ = (s * s * (prior_var_ - explained_).array().max(0.0)).matrix();
}

}  // namespace gp
}  // namespace active_jammer_localization
