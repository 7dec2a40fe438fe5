// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/posterior_cache.h"

#include <algorithm>
#include <stdexcept>

namespace active_jammer_localization
{
namespace localization
{
namespace
{
/** @brief In-place lower Cholesky of A with jitter escalation (1e-10 .. 1e-2 relative); returns the jitter. */
double choleskyWithJitter(Eigen::MatrixXd& A)
{
  const Eigen::Index n = A.rows();
  if (n == 0)
    return 0.0;
  const double scale = std::max(A.diagonal().mean(), 1e-12);
  double jitter = 0.0;
  for (int step = 0; step < 10; ++step)
  {
    Eigen::MatrixXd B = A;
    if (jitter > 0.0)
      B.diagonal().array() += jitter;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(B);
    if (llt.info() == Eigen::Success)
    {
      A = B.triangularView<Eigen::Lower>();
      return jitter;
    }
    jitter = jitter == 0.0 ? 1e-10 * scale : jitter * 10.0;
  }
  throw std::runtime_error("PosteriorCache: covariance matrix is not positive definite even with jitter");
}
}  // namespace

PosteriorCache::PosteriorCache(Eigen::MatrixXd query, bool with_variance, int capacity)
  : query_(std::move(query)), with_variance_(with_variance), capacity_(std::max(capacity, 1))
{
  X_.resize(capacity_, query_.cols());
  r_.resize(capacity_);
  noise_.resize(capacity_);
  L_.setZero(capacity_, capacity_);
  a_.resize(capacity_);
  V_.resize(capacity_, query_.rows());
}

void PosteriorCache::ensureCapacity(Eigen::Index n)
{
  if (n <= capacity_)
    return;
  const Eigen::Index c = std::max(n, 2 * capacity_);
  X_.conservativeResize(c, Eigen::NoChange);
  r_.conservativeResize(c);
  noise_.conservativeResize(c);
  a_.conservativeResize(c);
  L_.conservativeResize(c, c);
  L_.rightCols(c - capacity_).setZero();
  L_.bottomRows(c - capacity_).setZero();
  V_.conservativeResize(c, Eigen::NoChange);
  capacity_ = c;
}

void PosteriorCache::rebuild(const gp::GpRegressor& gp)
{
  const gp::Kernel& k = gp.kernel();
  const gp::MeanFunction& m = gp.meanFunction();
  scaling_ = gp.scaling();
  n_ = gp.size();
  ensureCapacity(n_);
  prior_mean_ = m.value(query_, scaling_);
  prior_var_ = k.diag(query_);
  if (n_ == 0)
  {
    jitter_ = 0.0;
    mean_std_ = prior_mean_;
    var_std_ = prior_var_;
    return;
  }
  const Eigen::MatrixXd& X = gp.X();
  X_.topRows(n_) = X;
  const Eigen::VectorXd w = gp.noiseScale().size() == n_ ? gp.noiseScale() : Eigen::VectorXd::Ones(n_);
  noise_.head(n_) = (gp.noiseVariance() * w.array() + gp.params().alpha).matrix();
  r_.head(n_) = ((gp.y().array() - scaling_.offset) / scaling_.scale).matrix() - m.value(X, scaling_);

  Eigen::MatrixXd K = k.cross(X, X);
  K.diagonal() += noise_.head(n_);
  jitter_ = choleskyWithJitter(K);
  L_.topLeftCorner(n_, n_) = K;
  auto L = L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>();
  a_.head(n_) = L.solve(r_.head(n_));

  V_.topRows(n_) = k.cross(X, query_).cast<float>();
  if (with_variance_)
  {
    Lf_ = L_.topLeftCorner(n_, n_).cast<float>();
    Lf_.triangularView<Eigen::Lower>().solveInPlace(V_.topRows(n_));
    mean_std_ = prior_mean_ + (V_.topRows(n_).transpose() * a_.head(n_).cast<float>()).cast<double>();
    var_std_ = prior_var_ - V_.topRows(n_).colwise().squaredNorm().transpose().cast<double>();
  }
}

void PosteriorCache::append(const gp::GpRegressor& gp, const Eigen::MatrixXd& Xb, const Eigen::VectorXd& yb,
                            const Eigen::VectorXd& wb)
{
  const Eigen::Index b = Xb.rows();
  if (b == 0)
    return;
  if (yb.size() != b || (wb.size() != 0 && wb.size() != b) || Xb.cols() != query_.cols())
    throw std::invalid_argument("PosteriorCache::append: inconsistent sizes");
  const gp::Kernel& k = gp.kernel();
  const gp::MeanFunction& m = gp.meanFunction();
  ensureCapacity(n_ + b);

  const Eigen::VectorXd w = wb.size() == b ? wb : Eigen::VectorXd::Ones(b);
  const Eigen::VectorXd noise_b = (gp.noiseVariance() * w.array() + gp.params().alpha).matrix();
  const Eigen::VectorXd r_b = ((yb.array() - scaling_.offset) / scaling_.scale).matrix() - m.value(Xb, scaling_);

  Eigen::MatrixXd S = k.cross(Xb, Xb);
  S.diagonal() += noise_b;
  Eigen::MatrixXd l;  // n x b: L^-1 K(X, B)
  Eigen::VectorXd rb_res = r_b;
  if (n_ > 0)
  {
    l = k.cross(X_.topRows(n_), Xb);
    L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solveInPlace(l);
    S.noalias() -= l.transpose() * l;
    rb_res.noalias() -= l.transpose() * a_.head(n_);
  }
  const double jit = choleskyWithJitter(S);
  jitter_ = std::max(jitter_, jit);
  auto L22 = S.triangularView<Eigen::Lower>();

  X_.middleRows(n_, b) = Xb;
  r_.segment(n_, b) = r_b;
  noise_.segment(n_, b) = noise_b;
  if (n_ > 0)
    L_.block(n_, 0, b, n_) = l.transpose();
  L_.block(n_, n_, b, b) = S;
  a_.segment(n_, b) = L22.solve(rb_res);

  Eigen::MatrixXf Kbf = k.cross(Xb, query_).cast<float>();  // b x |F|
  if (with_variance_)
  {
    if (n_ > 0)
      Kbf.noalias() -= l.transpose().cast<float>() * V_.topRows(n_);
    Kbf = S.cast<float>().triangularView<Eigen::Lower>().solve(Kbf);
    V_.middleRows(n_, b) = Kbf;
    mean_std_ += (Kbf.transpose() * a_.segment(n_, b).cast<float>()).cast<double>();
    var_std_ -= Kbf.colwise().squaredNorm().transpose().cast<double>();
  }
  else
  {
    V_.middleRows(n_, b) = Kbf;
  }
  n_ += b;
}

Eigen::VectorXd PosteriorCache::solveAlpha() const
{
  return L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose().solve(a_.head(n_));
}

Eigen::VectorXd PosteriorCache::mean() const
{
  Eigen::VectorXd mu;
  if (n_ == 0)
    mu = prior_mean_;
  else if (with_variance_)
    mu = mean_std_;
  else
    mu = prior_mean_ + (V_.topRows(n_).transpose() * solveAlpha().cast<float>()).cast<double>();
  return (mu.array() * scaling_.scale + scaling_.offset).matrix();
}

Eigen::VectorXd PosteriorCache::variance() const
{
  if (!with_variance_ && n_ > 0)
    return Eigen::VectorXd();
  const Eigen::VectorXd& v = n_ == 0 ? prior_var_ : var_std_;
  return (v.array().max(0.0) * scaling_.scale * scaling_.scale).matrix();
}

}  // namespace localization
}  // namespace active_jammer_localization
