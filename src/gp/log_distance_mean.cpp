// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/log_distance_mean.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace active_jammer_localization
{
namespace gp
{
namespace
{
constexpr double kLn10 = 2.30258509299404568402;
}

LogDistanceMean::LogDistanceMean(const Params& params) : params_(params), gamma_(params.gamma_init)
{
  if (!(params.length_scale_m > 0.0) || !(params.d0_m > 0.0) || !(params.gamma_min <= params.gamma_max) ||
      !(params.gamma_min > 0.0))
  {
    throw std::invalid_argument("LogDistanceMean: need length_scale_m > 0, d0_m > 0, 0 < gamma_min <= gamma_max");
  }
  lower_.resize(4);
  upper_.resize(4);
  lower_ << -1e3, -1e3, -300.0, params.gamma_min;
  upper_ << 1e3, 1e3, 300.0, params.gamma_max;
  gamma_ = std::min(std::max(gamma_, params.gamma_min), params.gamma_max);
}

Eigen::VectorXd LogDistanceMean::params() const
{
  Eigen::VectorXd p(4);
  p << theta_(0), theta_(1), p0_, gamma_;
  return p;
}

void LogDistanceMean::setParams(const Eigen::VectorXd& params)
{
  if (params.size() != 4 || !params.allFinite())
  {
    throw std::invalid_argument("LogDistanceMean: expected 4 finite parameters [theta_x, theta_y, p0_dbm, gamma]");
  }
  theta_ = params.head<2>();
  p0_ = params(2);
  gamma_ = params(3);
  initialized_ = true;
}

Eigen::VectorXd LogDistanceMean::rawValue(const Eigen::MatrixXd& X) const
{
  const double L = params_.length_scale_m;
  const Eigen::ArrayXd dx = X.col(0).array() - theta_(0);
  const Eigen::ArrayXd dy = X.col(1).array() - theta_(1);
  const Eigen::ArrayXd d = (L * (dx.square() + dy.square()).sqrt()).max(params_.d0_m);
  return (p0_ - 10.0 * gamma_ * d.log10()).matrix();
}

Eigen::VectorXd LogDistanceMean::value(const Eigen::MatrixXd& X, const TargetScaling& scaling) const
{
  return ((rawValue(X).array() - scaling.offset) / scaling.scale).matrix();
}

Eigen::MatrixXd LogDistanceMean::gradient(const Eigen::MatrixXd& X, const TargetScaling& scaling) const
{
  const double L = params_.length_scale_m;
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd G(n, 4);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double dx = X(i, 0) - theta_(0), dy = X(i, 1) - theta_(1);
    const double r2 = dx * dx + dy * dy;
    const double dm = L * std::sqrt(r2);
    if (dm > params_.d0_m)
    {
      // d/dtheta of -10 gamma log10 |p - theta| = 10 gamma / ln10 * (p - theta) / |p - theta|^2
      const double c = 10.0 * gamma_ / (kLn10 * r2);
      G(i, 0) = c * dx;
      G(i, 1) = c * dy;
      G(i, 3) = -10.0 * std::log10(dm);
    }
    else
    {
      G(i, 0) = 0.0;
      G(i, 1) = 0.0;
      G(i, 3) = -10.0 * std::log10(params_.d0_m);
    }
    G(i, 2) = 1.0;
  }
  return G / scaling.scale;
}

void LogDistanceMean::setCandidatePoints(const Eigen::MatrixXd& candidates)
{
  if (candidates.cols() < 2 || !candidates.leftCols(2).allFinite())
  {
    throw std::invalid_argument("LogDistanceMean::setCandidatePoints: need finite rows with >= 2 columns (px, py)");
  }
  candidates_ = candidates.leftCols(2);
}

Eigen::Vector2d LogDistanceMean::fitAmplitude(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                              const Eigen::Vector2d& theta) const
{
  const double L = params_.length_scale_m;
  const Eigen::ArrayXd dx = X.col(0).array() - theta(0);
  const Eigen::ArrayXd dy = X.col(1).array() - theta(1);
  const Eigen::ArrayXd t = -10.0 * (L * (dx.square() + dy.square()).sqrt()).max(params_.d0_m).log10();
  // y = P0 + gamma t: ordinary least squares, gamma clamped to its box.
  const double tm = t.mean(), ym = y.mean();
  const double stt = (t - tm).square().sum();
  double gamma = stt > 1e-12 ? ((t - tm) * (y.array() - ym)).sum() / stt : params_.gamma_init;
  if (!std::isfinite(gamma))
  {
    gamma = params_.gamma_init;
  }
  gamma = std::min(std::max(gamma, params_.gamma_min), params_.gamma_max);
  double p0 = ym - gamma * tm;
  p0 = std::min(std::max(p0, lower_(2)), upper_(2));
  return Eigen::Vector2d(p0, gamma);
}

void LogDistanceMean::adaptToData(const Eigen::MatrixXd& X, const Eigen::VectorXd& y)
{
  if (X.rows() == 0)
  {
    return;
  }
  const Eigen::MatrixXd& box = candidates_.rows() > 0 ? candidates_ : X;
  Eigen::Vector2d lo = box.leftCols(2).colwise().minCoeff().transpose();
  Eigen::Vector2d hi = box.leftCols(2).colwise().maxCoeff().transpose();
  const double pad = 1e-6;
  lower_.head<2>() = lo.array() - pad;
  upper_.head<2>() = hi.array() + pad;
  const double ymax = y.maxCoeff();
  lower_(2) = ymax - 10.0;
  upper_(2) = ymax + params_.p0_margin_db;
  if (!initialized_)
  {
    Eigen::Index best = 0;
    y.maxCoeff(&best);
    theta_ = X.row(best).head<2>().transpose();
    const Eigen::Vector2d a = fitAmplitude(X, y, theta_);
    p0_ = a(0);
    gamma_ = a(1);
    initialized_ = true;
  }
  theta_ = theta_.cwiseMax(lower_.head<2>()).cwiseMin(upper_.head<2>());
  p0_ = std::min(std::max(p0_, lower_(2)), upper_(2));
  gamma_ = std::min(std::max(gamma_, lower_(3)), upper_(3));
}

std::vector<Eigen::VectorXd> LogDistanceMean::startPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                                          int count, std::mt19937& rng) const
{
  std::vector<Eigen::VectorXd> starts;
  if (X.rows() == 0)
  {
    return MeanFunction::startPoints(X, y, count, rng);
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(X.rows()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&y](Eigen::Index a, Eigen::Index b) { return y(a) > y(b); });
  const int top = std::max(1, std::min<int>(params_.best_readings, static_cast<int>(X.rows())));
  const int from_best = static_cast<int>(std::lround(params_.best_reading_fraction * count));
  // Jitter around a best reading: ~10 m, in normalised units.
  std::normal_distribution<double> jitter(0.0, 10.0 / params_.length_scale_m);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i)
  {
    Eigen::Vector2d theta;
    if (i < from_best)
    {
      const Eigen::Index k = order[static_cast<std::size_t>(i % top)];
      theta = X.row(k).head<2>().transpose();
      if (i >= top)
      {
        theta += Eigen::Vector2d(jitter(rng), jitter(rng));
      }
    }
    else if (candidates_.rows() > 0)
    {
      std::uniform_int_distribution<Eigen::Index> pick(0, candidates_.rows() - 1);
      theta = candidates_.row(pick(rng)).transpose();
    }
    else
    {
      theta = Eigen::Vector2d(lower_(0) + (upper_(0) - lower_(0)) * u(rng), lower_(1) + (upper_(1) - lower_(1)) * u(rng));
    }
    theta = theta.cwiseMax(lower_.head<2>()).cwiseMin(upper_.head<2>());
    const Eigen::Vector2d a = fitAmplitude(X, y, theta);
    Eigen::VectorXd p(4);
    p << theta, a;
    starts.push_back(p);
  }
  return starts;
}

}  // namespace gp
}  // namespace active_jammer_localization
