// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/posterior_cache.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cholesky.h"
#include "dense_kernels.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
// Query rows per block of the rebuild's cross-covariance (n x 2048 doubles at a time).
constexpr Eigen::Index kQueryBlock = 2048;

/** @brief The noise diagonal s_n^2 w_i + alpha of GpRegressor for the noise scales w (standardised units). */
Eigen::VectorXd noiseDiagonal(const GpRegressor& gp, const Eigen::VectorXd& w)
{
  return (gp.noiseVariance() * w.array() + gp.params().alpha).matrix();
}

/** @brief Cholesky with the regressor's jitter escalation; only the lower triangle is kept. */
void factorLower(const GpRegressor& gp, Eigen::MatrixXd& A)
{
  detail::choleskyWithJitter(A, gp.params().jitter_start, gp.params().jitter_steps);
  A.triangularView<Eigen::StrictlyUpper>().setZero();
}
}  // namespace

PosteriorCache::PosteriorCache(Eigen::MatrixXd query, bool with_variance, int capacity)
  : query_(std::move(query)), with_variance_(with_variance), capacity_(std::max(capacity, 1))
{
  L_.setZero(capacity_, capacity_);
  a_.resize(capacity_);
  V_.resize(capacity_, query_.rows());
}

void PosteriorCache::ensureCapacity(Eigen::Index n)
{
  if (n <= capacity_)
    return;
  const Eigen::Index c = std::max(n, 2 * capacity_);
  a_.conservativeResize(c);
  L_.conservativeResize(c, c);
  L_.rightCols(c - capacity_).setZero();
  L_.bottomRows(c - capacity_).setZero();
  V_.conservativeResize(c, Eigen::NoChange);
  capacity_ = c;
}

void PosteriorCache::rebuild(const GpRegressor& gp)
{
  const Kernel& k = gp.kernel();
  const MeanFunction& m = gp.meanFunction();
  if (query_.rows() > 0 && query_.cols() != k.dimension())
  {
    throw std::invalid_argument("PosteriorCache: query rows have " + std::to_string(query_.cols()) +
                                " columns, the kernel expects " + std::to_string(k.dimension()));
  }
  ++rebuilds_;
  scaling_ = gp.scaling();
  hyperparameters_ = gp.hyperparameters();
  n_ = gp.size();
  ensureCapacity(n_);
  prior_mean_ = m.value(query_, scaling_);
  prior_var_ = k.diag(query_);
  if (n_ == 0)
  {
    mean_std_ = prior_mean_;
    var_std_ = prior_var_;
    finish();
    return;
  }
  const Eigen::MatrixXd& X = gp.X();
  const Eigen::VectorXd w = gp.noiseScale().size() == n_ ? gp.noiseScale() : Eigen::VectorXd::Ones(n_);
  const Eigen::VectorXd r = ((gp.y().array() - scaling_.offset) / scaling_.scale).matrix() - m.value(X, scaling_);

  Eigen::MatrixXd K = k.cross(X, X);
  K.diagonal() += noiseDiagonal(gp, w);
  factorLower(gp, K);
  L_.topLeftCorner(n_, n_) = K;
  auto L = L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>();
  a_.head(n_) = L.solve(r);

  // V = L^-1 K(X, Q) by query blocks: the double cross-covariance of one block at a time (not n x |Q| doubles),
  // times the float inverse factor (a lower-shaped product runs at the FMA kernel's rate; a float triangular solve
  // is Eigen's SSE2 loop).
  const Eigen::MatrixXf Linv =
      with_variance_ ? detail::lowerInverse(L_.topLeftCorner(n_, n_)).cast<float>() : Eigen::MatrixXf();
  for (Eigen::Index q0 = 0; q0 < query_.rows(); q0 += kQueryBlock)
  {
    const Eigen::Index nq = std::min(kQueryBlock, query_.rows() - q0);
    auto Vb = V_.block(0, q0, n_, nq);
    if (with_variance_)
    {
      const Eigen::MatrixXf Kb = k.cross(X, query_.middleRows(q0, nq)).cast<float>();
      detail::multiplyAccumulate(Linv, detail::Shape::kLower, Kb, Vb, true);
    }
    else
    {
      Vb = k.cross(X, query_.middleRows(q0, nq)).cast<float>();
    }
  }
  if (with_variance_)
  {
    mean_std_ = prior_mean_ + (V_.topRows(n_).transpose() * a_.head(n_).cast<float>()).cast<double>();
    var_std_ = prior_var_ - V_.topRows(n_).colwise().squaredNorm().transpose().cast<double>();
  }
  finish();
}

void PosteriorCache::append(const GpRegressor& gp)
{
  if (gp.size() < n_ || gp.scaling().offset != scaling_.offset || gp.scaling().scale != scaling_.scale ||
      gp.hyperparameters() != hyperparameters_)
  {
    throw std::logic_error("PosteriorCache::append: the regressor was refitted or lost readings since rebuild(); "
                           "call rebuild()");
  }
  const Eigen::Index b = gp.size() - n_;
  if (b == 0)
    return;
  ++appends_;
  const Kernel& k = gp.kernel();
  const MeanFunction& m = gp.meanFunction();
  ensureCapacity(n_ + b);
  const Eigen::MatrixXd Xb = gp.X().bottomRows(b);
  const Eigen::VectorXd r_b =
      ((gp.y().tail(b).array() - scaling_.offset) / scaling_.scale).matrix() - m.value(Xb, scaling_);

  // Block Cholesky: the new rows of L are [l^T, L22] with l = L^-1 K(X, B), L22 L22^T = K(B, B) + D_b - l^T l.
  Eigen::MatrixXd S = k.cross(Xb, Xb);
  S.diagonal() += noiseDiagonal(gp, gp.noiseScale().tail(b));
  Eigen::MatrixXd l;  // n x b
  Eigen::VectorXd rb_res = r_b;
  if (n_ > 0)
  {
    l = k.cross(gp.X().topRows(n_), Xb);
    L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solveInPlace(l);
    S.noalias() -= l.transpose() * l;
    rb_res.noalias() -= l.transpose() * a_.head(n_);
  }
  factorLower(gp, S);
  auto L22 = S.triangularView<Eigen::Lower>();
  if (n_ > 0)
    L_.block(n_, 0, b, n_) = l.transpose();
  L_.block(n_, n_, b, b) = S;
  a_.segment(n_, b) = L22.solve(rb_res);

  Eigen::MatrixXf Kbf = k.cross(Xb, query_).cast<float>();  // b x |Q|
  if (with_variance_)
  {
    // New rows of V: L22^-1 (K(B, Q) - l^T V).
    if (n_ > 0)
      detail::multiplyAccumulate(-l.transpose().cast<float>(), detail::Shape::kDense, V_.topRows(n_), Kbf);
    auto Vb = V_.middleRows(n_, b);
    detail::multiplyAccumulate(detail::lowerInverse(S).cast<float>(), detail::Shape::kLower, Kbf, Vb, true);
    mean_std_ += (Vb.transpose() * a_.segment(n_, b).cast<float>()).cast<double>();
    var_std_ -= Vb.colwise().squaredNorm().transpose().cast<double>();
  }
  else
  {
    V_.middleRows(n_, b) = Kbf;
  }
  n_ += b;
  finish();
}

Eigen::VectorXd PosteriorCache::varianceAfter(const GpRegressor& gp, const std::vector<int>& at) const
{
  if (!with_variance_)
    throw std::logic_error("PosteriorCache::varianceAfter: built without variance");
  if (gp.hyperparameters() != hyperparameters_ && n_ > 0)
    throw std::logic_error("PosteriorCache::varianceAfter: the regressor was refitted since rebuild()");
  if (at.empty())
    return variance_;
  const Eigen::Index m = static_cast<Eigen::Index>(at.size());
  Eigen::MatrixXd Xa(m, query_.cols());
  for (Eigen::Index j = 0; j < m; ++j)
  {
    if (at[j] < 0 || at[j] >= query_.rows())
      throw std::out_of_range("PosteriorCache::varianceAfter: query index " + std::to_string(at[j]) +
                              " outside [0, " + std::to_string(query_.rows()) + ")");
    Xa.row(j) = query_.row(at[j]);
  }
  // Posterior covariance of Q with the rows `at`, standardised: k(Q, A) - V^T V_A.
  Eigen::MatrixXd C = gp.kernel().cross(query_, Xa);
  if (n_ > 0)
  {
    Eigen::MatrixXf Va(n_, m);
    for (Eigen::Index j = 0; j < m; ++j)
      Va.col(j) = V_.topRows(n_).col(at[j]);
    C.noalias() -= (V_.topRows(n_).transpose() * Va).cast<double>();
  }
  Eigen::MatrixXd S(m, m);
  for (Eigen::Index j = 0; j < m; ++j)
    S.row(j) = C.row(at[j]);
  S = 0.5 * (S + S.transpose()).eval();
  S.diagonal().array() += gp.noiseVariance() + gp.params().alpha;
  factorLower(gp, S);
  // B = C L_S^-T: the variance drops by the squared row norms of B.
  const Eigen::MatrixXd B = S.triangularView<Eigen::Lower>().solve(C.transpose()).transpose();
  const Eigen::VectorXd v = n_ == 0 ? prior_var_ : var_std_;
  return ((v - B.rowwise().squaredNorm()).array().max(0.0) * scaling_.scale * scaling_.scale).matrix();
}

void PosteriorCache::finish()
{
  Eigen::VectorXd mu;
  if (n_ == 0)
    mu = prior_mean_;
  else if (with_variance_)
    mu = mean_std_;
  else
  {
    const Eigen::VectorXd alpha =
        L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose().solve(a_.head(n_));  // (K + D)^-1 r
    mu = prior_mean_ + (V_.topRows(n_).transpose() * alpha.cast<float>()).cast<double>();
  }
  mean_ = (mu.array() * scaling_.scale + scaling_.offset).matrix();
  if (with_variance_)
  {
    const Eigen::VectorXd& v = n_ == 0 ? prior_var_ : var_std_;
    variance_ = (v.array().max(0.0) * scaling_.scale * scaling_.scale).matrix();
  }
  else
  {
    variance_.resize(0);
  }
}

}  // namespace gp
}  // namespace active_jammer_localization
