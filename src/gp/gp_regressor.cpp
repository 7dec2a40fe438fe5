// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/gp_regressor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "active_jammer_localization/gp/log_distance_mean.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "active_jammer_localization/gp/zero_mean.h"
#include "cholesky.h"
#include "dense_kernels.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
constexpr double kLog2Pi = 1.83787706640934548356;
constexpr Eigen::Index kPredictChunk = 2048;  // query rows per block: keeps the cross-covariance in cache
}  // namespace

GpRegressor::GpRegressor(KernelPtr kernel, MeanFunctionPtr mean, const GpParams& params)
  : kernel_(kernel ? std::move(kernel) : std::make_unique<TwoScaleSeKernel>())
  , mean_(mean ? std::move(mean) : std::make_unique<ZeroMean>())
  , params_(params)
  , noise_variance_(params.noise_variance)
{
  if (!(params.noise_min > 0.0) || !(params.noise_max >= params.noise_min) || !(params.alpha >= 0.0) ||
      !(params.noise_variance > 0.0))
  {
    throw std::invalid_argument("GpRegressor: need noise_variance > 0, 0 < noise_min <= noise_max, alpha >= 0");
  }
  noise_variance_ = std::min(std::max(noise_variance_, params.noise_min), params.noise_max);
  X_.resize(0, kernel_->dimension());
}

GpRegressor::GpRegressor(const GpRegressor& o)
  : kernel_(o.kernel_->clone())
  , mean_(o.mean_->clone())
  , params_(o.params_)
  , noise_variance_(o.noise_variance_)
  , X_(o.X_)
  , y_(o.y_)
  , w_(o.w_)
  , scaling_(o.scaling_)
  , replicates_(o.replicates_)
  , L_(o.L_)
  , L_inv_(o.L_inv_)
  , alpha_(o.alpha_)
  , v_(o.v_)
  , lml_(o.lml_)
  , factor_status_(o.factor_status_)
  , data_status_(o.data_status_)
  , workspace_(o.workspace_)
{
}

GpRegressor& GpRegressor::operator=(const GpRegressor& o)
{
  if (this != &o)
  {
    GpRegressor tmp(o);
    *this = std::move(tmp);
  }
  return *this;
}

void GpRegressor::filterRows(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w,
                             Eigen::MatrixXd& Xo, Eigen::VectorXd& yo, Eigen::VectorXd& wo)
{
  if (X.rows() != y.size() || (w.size() != 0 && w.size() != y.size()))
  {
    std::ostringstream msg;
    msg << "GpRegressor: " << X.rows() << " feature rows, " << y.size() << " targets, " << w.size()
        << " noise scales (need equal counts; empty noise scales = all 1)";
    throw std::invalid_argument(msg.str());
  }
  if (X.rows() > 0 && X.cols() != kernel_->dimension())
  {
    throw std::invalid_argument("GpRegressor: feature rows have " + std::to_string(X.cols()) +
                                " columns, the kernel expects " + std::to_string(kernel_->dimension()));
  }
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < y.size(); ++i)
  {
    const double wi = w.size() ? w(i) : 1.0;
    if (validReading(X.row(i), y(i), wi))
    {
      keep.push_back(i);
    }
    else
    {
      ++data_status_.rejected_nonfinite;
      std::ostringstream msg;
      msg << "rejected reading " << i << " (y = " << y(i) << ", noise scale = " << wi
          << "): non-finite value or non-positive noise scale; " << data_status_.rejected_nonfinite
          << " rejected so far";
      data_status_.last_warning = msg.str();
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
  Xo.resize(n, kernel_->dimension());
  yo.resize(n);
  wo.resize(n);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    const Eigen::Index i = keep[static_cast<std::size_t>(k)];
    Xo.row(k) = X.row(i);
    yo(k) = y(i);
    wo(k) = w.size() ? w(i) : 1.0;
  }
}

void GpRegressor::countDuplicates(const Eigen::MatrixXd& Xnew, Eigen::Index existing)
{
  // Rows of Xnew equal to an earlier row of X_ (X_ already holds Xnew at its end).
  for (Eigen::Index i = 0; i < Xnew.rows(); ++i)
  {
    const Eigen::Index self = existing + i;
    for (Eigen::Index j = 0; j < self; ++j)
    {
      if ((X_.row(j) - X_.row(self)).cwiseAbs().maxCoeff() == 0.0)
      {
        ++data_status_.duplicates;
        break;
      }
    }
  }
}

void GpRegressor::setData(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale)
{
  Eigen::MatrixXd Xc;
  Eigen::VectorXd yc, wc;
  filterRows(X, y, noise_scale, Xc, yc, wc);
  data_status_.accepted = Xc.rows();
  X_ = Xc;
  y_ = yc;
  w_ = wc;
  countDuplicates(X_, 0);
}

void GpRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale,
                      const ReplicateTerms& replicates)
{
  if (!(replicates.scaling.scale > 0.0) || !std::isfinite(replicates.scaling.offset) ||
      !std::isfinite(replicates.scaling.scale))
  {
    throw std::invalid_argument("GpRegressor::fit: the replicates' scaling needs a finite offset and scale > 0");
  }
  setData(X, y, noise_scale);
  scaling_ = replicates.scaling;
  replicates_ = replicates;
  data_status_.constant_targets = false;
  mean_->adaptToData(X_, y_);
  workspace_.prepare(X_);
  condition();
}

double GpRegressor::replicateLml(double s2, double* d_log_s2) const
{
  const double extra = static_cast<double>(replicates_.extra_readings);
  const double ss = replicates_.scatter_db2 / (scaling_.scale * scaling_.scale);
  if (d_log_s2)
    *d_log_s2 = -0.5 * extra + 0.5 * ss / s2;
  if (extra == 0.0 && ss == 0.0 && replicates_.log_scale == 0.0)
    return 0.0;
  return -0.5 * extra * (kLog2Pi + std::log(s2)) + replicates_.log_scale - 0.5 * ss / s2;
}

void GpRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale)
{
  setData(X, y, noise_scale);

  scaling_ = TargetScaling();
  data_status_.constant_targets = false;
  replicates_ = ReplicateTerms();
  if (params_.standardize && y_.size() > 0)
  {
    const double mean = y_.mean();
    const double sd = std::sqrt((y_.array() - mean).square().mean());
    scaling_ = standardScaling(static_cast<long>(y_.size()), mean, sd, &data_status_.constant_targets);
  }
  mean_->adaptToData(X_, y_);
  workspace_.prepare(X_);
  condition();
}

Eigen::VectorXd GpRegressor::standardizedResidual() const
{
  return (y_.array() - scaling_.offset).matrix() / scaling_.scale - mean_->value(X_, scaling_);
}

Eigen::VectorXd GpRegressor::noiseDiagonal(const Eigen::VectorXd& w) const
{
  return (noise_variance_ * w.array() + params_.alpha).matrix();
}

void GpRegressor::condition()
{
  const Eigen::Index n = X_.rows();
  if (n == 0)
  {
    L_.resize(0, 0);
    L_inv_.resize(0, 0);
    alpha_.resize(0);
    v_.resize(0);
    lml_ = 0.0;
    factor_status_ = FactorStatus();
    return;
  }
  Eigen::MatrixXd A = kernel_->gram(workspace_);
  A.diagonal() += noiseDiagonal(w_);
  factor_status_ = detail::choleskyWithJitter(A, params_.jitter_start, params_.jitter_steps);
  L_ = A.triangularView<Eigen::Lower>();
  L_inv_ = detail::lowerInverse(L_);
  const Eigen::VectorXd r = standardizedResidual();
  v_ = L_.triangularView<Eigen::Lower>().solve(r);
  alpha_ = L_.transpose().triangularView<Eigen::Upper>().solve(v_);
  lml_ = -0.5 * v_.squaredNorm() - L_.diagonal().array().log().sum() - 0.5 * static_cast<double>(n) * kLog2Pi +
         replicateLml(noise_variance_, nullptr);
}

void GpRegressor::addPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale)
{
  if (X_.rows() == 0)
  {
    fit(X, y, noise_scale);  // nothing to extend: a first fit also sets the scaling
    return;
  }
  Eigen::MatrixXd Xn;
  Eigen::VectorXd yn, wn;
  filterRows(X, y, noise_scale, Xn, yn, wn);
  const Eigen::Index n = X_.rows(), m = Xn.rows();
  if (m == 0)
  {
    return;
  }
  data_status_.accepted += m;
  X_.conservativeResize(n + m, Eigen::NoChange);
  X_.bottomRows(m) = Xn;
  y_.conservativeResize(n + m);
  y_.tail(m) = yn;
  w_.conservativeResize(n + m);
  w_.tail(m) = wn;
  countDuplicates(Xn, n);
  workspace_.prepare(X_);
  if (factor_status_.decomposition == Decomposition::kEigenClamp)
  {
    condition();
    return;
  }
  // Block Cholesky: [A11 A12; A21 A22] = [L 0; B^T L22][L^T B; 0 L22^T], B = L^-1 A12, L22 L22^T = A22 - B^T B.
  const Eigen::MatrixXd A12 = kernel_->cross(X_.topRows(n), Xn);
  Eigen::MatrixXd A22 = kernel_->cross(Xn, Xn);
  A22.diagonal() += noiseDiagonal(wn);
  A22.diagonal().array() += factor_status_.jitter;  // same jitter as the existing block
  const Eigen::MatrixXd B = L_inv_.triangularView<Eigen::Lower>() * A12;
  Eigen::MatrixXd S = A22 - B.transpose() * B;
  if (!detail::choleskyInPlace(S))
  {
    condition();  // the new block is (numerically) dependent: full factorisation with jitter escalation
    return;
  }
  const Eigen::MatrixXd L22 = S.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd L22inv = L22.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(m, m));
  L_.conservativeResize(n + m, n + m);
  L_.topRightCorner(n, m).setZero();
  L_.bottomLeftCorner(m, n) = B.transpose();
  L_.bottomRightCorner(m, m) = L22;
  // L^-1 of the extended factor: [Linv 0; -L22^-1 B^T Linv, L22^-1].
  const Eigen::MatrixXd lower_left = -L22inv * (B.transpose() * L_inv_.triangularView<Eigen::Lower>());
  L_inv_.conservativeResize(n + m, n + m);
  L_inv_.topRightCorner(n, m).setZero();
  L_inv_.bottomLeftCorner(m, n) = lower_left;
  L_inv_.bottomRightCorner(m, m) = L22inv;
  const Eigen::VectorXd r = standardizedResidual();
  // The first n entries of L^-1 r are unchanged; forward-substitute only the new block.
  Eigen::VectorXd v(n + m);
  v.head(n) = v_;
  v.tail(m) = L22.triangularView<Eigen::Lower>().solve(r.tail(m) - B.transpose() * v_);
  v_ = v;
  alpha_ = L_.transpose().triangularView<Eigen::Upper>().solve(v_);
  lml_ = -0.5 * v_.squaredNorm() - L_.diagonal().array().log().sum() - 0.5 * static_cast<double>(n + m) * kLog2Pi +
         replicateLml(noise_variance_, nullptr);
}

void GpRegressor::predict(const Eigen::MatrixXd& Xq, Eigen::VectorXd& mean, Eigen::VectorXd& variance,
                          bool include_noise) const
{
  if (Xq.cols() != kernel_->dimension())
  {
    throw std::invalid_argument("GpRegressor::predict: query rows have " + std::to_string(Xq.cols()) +
                                " columns, the kernel expects " + std::to_string(kernel_->dimension()));
  }
  const Eigen::Index m = Xq.rows(), n = X_.rows();
  const double s = scaling_.scale, s2 = s * s;
  mean.resize(m);
  variance.resize(m);
  for (Eigen::Index start = 0; start < m; start += kPredictChunk)
  {
    const Eigen::Index c = std::min(kPredictChunk, m - start);
    const Eigen::MatrixXd Xc = Xq.middleRows(start, c);
    Eigen::VectorXd mu = mean_->value(Xc, scaling_);
    Eigen::VectorXd var = kernel_->diag(Xc);
    if (n > 0)
    {
      const Eigen::MatrixXd Kt = kernel_->cross(X_, Xc);  // n x c
      mu.noalias() += Kt.transpose() * alpha_;
      // var = k(x, x) - |L^-1 k(X, x)|^2, as one triangular matrix product for the whole block.
      Eigen::MatrixXd V;
      detail::multiply(L_inv_, detail::Shape::kLower, Kt, V);
      var -= V.colwise().squaredNorm().transpose();
    }
    mean.segment(start, c) = (scaling_.offset + s * mu.array()).matrix();
    variance.segment(start, c) = (s2 * var.array().max(0.0)).matrix();
  }
  if (include_noise)
  {
    variance.array() += s2 * (noise_variance_ + params_.alpha);
  }
}

Eigen::VectorXd GpRegressor::predictMean(const Eigen::MatrixXd& Xq) const
{
  if (Xq.cols() != kernel_->dimension())
  {
    throw std::invalid_argument("GpRegressor::predictMean: wrong feature dimension");
  }
  Eigen::VectorXd mu = mean_->value(Xq, scaling_);
  if (X_.rows() > 0)
  {
    for (Eigen::Index start = 0; start < Xq.rows(); start += kPredictChunk)
    {
      const Eigen::Index c = std::min(kPredictChunk, Xq.rows() - start);
      mu.segment(start, c).noalias() += kernel_->cross(Xq.middleRows(start, c), X_) * alpha_;
    }
  }
  return (scaling_.offset + scaling_.scale * mu.array()).matrix();
}

Eigen::VectorXd GpRegressor::samplePosterior(const Eigen::MatrixXd& Xq, std::mt19937& rng, int num_features) const
{
  if (num_features < 1)
  {
    throw std::invalid_argument("GpRegressor::samplePosterior: num_features must be >= 1");
  }
  const SpectralFeatures feat = kernel_->spectralFeatures(num_features, rng);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::VectorXd xi(feat.amplitudes.size());
  for (Eigen::Index j = 0; j < xi.size(); ++j)
  {
    xi(j) = n01(rng);
  }
  // Pathwise conditioning (Wilson et al. 2020): f* = f_prior + k(., X) A^-1 (r - f_prior(X) - eps).
  Eigen::VectorXd correction;
  const Eigen::Index n = X_.rows();
  if (n > 0)
  {
    Eigen::VectorXd eps(n);
    const Eigen::VectorXd nd = noiseDiagonal(w_).array() + factor_status_.jitter;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      eps(i) = std::sqrt(nd(i)) * n01(rng);
    }
    const Eigen::VectorXd r = standardizedResidual();
    const Eigen::VectorXd resid = r - feat.evaluate(X_) * xi - eps;
    correction = L_inv_.transpose().triangularView<Eigen::Upper>() * (L_inv_.triangularView<Eigen::Lower>() * resid);
  }
  Eigen::VectorXd out(Xq.rows());
  for (Eigen::Index start = 0; start < Xq.rows(); start += kPredictChunk)
  {
    const Eigen::Index c = std::min(kPredictChunk, Xq.rows() - start);
    const Eigen::MatrixXd Xc = Xq.middleRows(start, c);
    Eigen::VectorXd f = mean_->value(Xc, scaling_) + feat.evaluate(Xc) * xi;
    if (n > 0)
    {
      f.noalias() += kernel_->cross(Xc, X_) * correction;
    }
    out.segment(start, c) = f;
  }
  return (scaling_.offset + scaling_.scale * out.array()).matrix();
}

int GpRegressor::numHyperparameters() const
{
  return kernel_->numParams() + (params_.fit_noise ? 1 : 0) + mean_->numParams();
}

Eigen::VectorXd GpRegressor::hyperparameters() const
{
  Eigen::VectorXd h(numHyperparameters());
  const int nk = kernel_->numParams();
  h.head(nk) = kernel_->logParams();
  int k = nk;
  if (params_.fit_noise)
  {
    h(k++) = std::log(noise_variance_);
  }
  h.tail(mean_->numParams()) = mean_->params();
  return h;
}

Eigen::VectorXd GpRegressor::bounds(bool upper) const
{
  Eigen::VectorXd h(numHyperparameters());
  const int nk = kernel_->numParams();
  h.head(nk) = upper ? kernel_->upperBounds() : kernel_->lowerBounds();
  if (params_.fit_noise)
  {
    h(nk) = std::log(upper ? params_.noise_max : params_.noise_min);
  }
  h.tail(mean_->numParams()) = upper ? mean_->upperBounds() : mean_->lowerBounds();
  return h;
}

Eigen::VectorXd GpRegressor::lowerBounds() const
{
  return bounds(false);
}

Eigen::VectorXd GpRegressor::upperBounds() const
{
  return bounds(true);
}

std::vector<std::string> GpRegressor::hyperparameterNames() const
{
  std::vector<std::string> names = kernel_->paramNames();
  if (params_.fit_noise)
  {
    names.push_back("log_noise_variance");
  }
  for (const auto& n : mean_->paramNames())
  {
    names.push_back("mean_" + n);
  }
  return names;
}

void GpRegressor::applyHyperparameters(const Eigen::VectorXd& h)
{
  if (h.size() != numHyperparameters() || !h.allFinite())
  {
    throw std::invalid_argument("GpRegressor: expected " + std::to_string(numHyperparameters()) +
                                " finite hyperparameters, got " + std::to_string(h.size()));
  }
  const int nk = kernel_->numParams();
  kernel_->setLogParams(h.head(nk));
  if (params_.fit_noise)
  {
    noise_variance_ = std::exp(h(nk));
  }
  if (mean_->numParams() > 0)
  {
    mean_->setParams(h.tail(mean_->numParams()));
  }
}

void GpRegressor::setHyperparameters(const Eigen::VectorXd& h)
{
  applyHyperparameters(h.cwiseMax(lowerBounds()).cwiseMin(upperBounds()));
  condition();
}

std::vector<Eigen::VectorXd> GpRegressor::sampleHyperparameters(int count, std::mt19937& rng) const
{
  std::vector<Eigen::VectorXd> out;
  const int nk = kernel_->numParams();
  std::uniform_real_distribution<double> u(std::log(params_.noise_min), std::log(params_.noise_max));
  for (int i = 0; i < count; ++i)
  {
    Eigen::VectorXd h(numHyperparameters());
    h.head(nk) = kernel_->sampleLogParams(rng);
    if (params_.fit_noise)
    {
      h(nk) = u(rng);
    }
    out.push_back(h);
  }
  if (mean_->numParams() > 0)
  {
    const std::vector<Eigen::VectorXd> m = mean_->startPoints(X_, y_, count, rng);
    for (int i = 0; i < count; ++i)
    {
      out[static_cast<std::size_t>(i)].tail(mean_->numParams()) = m[static_cast<std::size_t>(i)];
    }
  }
  return out;
}

double GpRegressor::lmlAndGradient(const Eigen::VectorXd& h, Eigen::VectorXd* gradient)
{
  const Eigen::Index n = X_.rows();
  const int p = numHyperparameters();
  if (gradient)
  {
    gradient->setZero(p);
  }
  if (n == 0)
  {
    return 0.0;
  }
  const Eigen::VectorXd saved = hyperparameters();
  applyHyperparameters(h);
  struct Restore
  {
    GpRegressor* self;
    const Eigen::VectorXd& h;
    ~Restore() { self->applyHyperparameters(h); }
  } restore{this, saved};

  Eigen::MatrixXd A = kernel_->gram(workspace_);
  A.diagonal() += noiseDiagonal(w_);
  if (!detail::choleskyInPlace(A))
  {
    return -std::numeric_limits<double>::infinity();
  }
  const Eigen::MatrixXd& LA = A;
  const auto L = LA.triangularView<Eigen::Lower>();
  const Eigen::VectorXd r = standardizedResidual();
  const Eigen::VectorXd v = L.solve(r);
  const Eigen::VectorXd alpha = LA.transpose().triangularView<Eigen::Upper>().solve(v);
  double d_replicates = 0.0;
  const double lml = -0.5 * v.squaredNorm() - A.diagonal().array().log().sum() -
                     0.5 * static_cast<double>(n) * kLog2Pi + replicateLml(noise_variance_, &d_replicates);
  if (!gradient)
  {
    return lml;
  }
  // W = alpha alpha^T - A^-1; dLML/dt = 0.5 sum(W .* dA/dt).
  // A^-1 = L^-T L^-1 (triangular factors: the product skips their zero halves).
  const Eigen::MatrixXd Linv = detail::lowerInverse(LA.triangularView<Eigen::Lower>());
  const Eigen::MatrixXd LinvT = Linv.transpose();
  Eigen::MatrixXd W;
  detail::multiply(LinvT, detail::Shape::kUpper, Linv, W, true);
  W *= -1.0;
  W.noalias() += alpha * alpha.transpose();
  const int nk = kernel_->numParams();
  gradient->head(nk) = 0.5 * kernel_->contractGradient(workspace_, W);
  int k = nk;
  if (params_.fit_noise)
  {
    (*gradient)(k++) = 0.5 * noise_variance_ * W.diagonal().dot(w_) + d_replicates;
  }
  if (mean_->numParams() > 0)
  {
    gradient->tail(mean_->numParams()) = mean_->gradient(X_, scaling_).transpose() * alpha;
  }
  return lml;
}

double GpRegressor::bestObserved() const
{
  return y_.size() ? y_.maxCoeff() : -std::numeric_limits<double>::infinity();
}

std::optional<Eigen::Vector2d> GpRegressor::theta() const
{
  const auto* ld = dynamic_cast<const LogDistanceMean*>(mean_.get());
  if (!ld)
  {
    return std::nullopt;
  }
  return ld->theta();
}

}  // namespace gp
}  // namespace active_jammer_localization
