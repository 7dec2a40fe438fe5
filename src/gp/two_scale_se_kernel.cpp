// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/two_scale_se_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dense_kernels.h"
#include "kernel_utils.h"

namespace active_jammer_localization
{
namespace gp
{
namespace
{
ComponentBounds box(double variance_min, double variance_max, double lengthscale_min, double lengthscale_max)
{
  ComponentBounds b;
  b.variance_min = variance_min;
  b.variance_max = variance_max;
  b.lengthscale_min_all = lengthscale_min;
  b.lengthscale_max_all = lengthscale_max;
  return b;
}
}  // namespace

ComponentBounds defaultLongBounds()
{
  return box(1e-2, 1e2, 0.1, 10.0);
}

ComponentBounds defaultShortBounds()
{
  return box(1e-3, 1e1, 0.005, 0.1);
}

TwoScaleSeKernel::TwoScaleSeKernel(const Params& params)
  : long_(params.dimension, params.long_variance, params.long_lengthscale, params.long_bounds)
  , short_(params.dimension, params.short_variance, params.short_lengthscale, params.short_bounds)
{
  const int d = params.dimension;
  if ((params.short_bounds.upper(d).array() > params.long_bounds.lower(d).array()).any())
  {
    throw std::invalid_argument("TwoScaleSeKernel: the short lengthscale box must end at or below the long box's "
                                "start in every dimension (short < long)");
  }
  // Initial values inside the boxes.
  setLogParams(logParams().cwiseMax(lowerBounds()).cwiseMin(upperBounds()));
}

Eigen::VectorXd TwoScaleSeKernel::logParams() const
{
  Eigen::VectorXd p(numParams());
  p << long_.logParams(), short_.logParams();
  return p;
}

void TwoScaleSeKernel::setLogParams(const Eigen::VectorXd& log_params)
{
  detail::checkFinite(log_params, numParams(), "TwoScaleSeKernel");
  long_.setLogParams(log_params.head(long_.numParams()));
  short_.setLogParams(log_params.tail(short_.numParams()));
}

Eigen::VectorXd TwoScaleSeKernel::lowerBounds() const
{
  Eigen::VectorXd p(numParams());
  p << long_.lowerBounds(), short_.lowerBounds();
  return p;
}

Eigen::VectorXd TwoScaleSeKernel::upperBounds() const
{
  Eigen::VectorXd p(numParams());
  p << long_.upperBounds(), short_.upperBounds();
  return p;
}

std::vector<std::string> TwoScaleSeKernel::paramNames() const
{
  std::vector<std::string> names;
  for (const auto& n : long_.paramNames())
  {
    names.push_back("long_" + n);
  }
  for (const auto& n : short_.paramNames())
  {
    names.push_back("short_" + n);
  }
  return names;
}

Eigen::MatrixXd TwoScaleSeKernel::cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const
{
  Eigen::MatrixXd K;
  if (detail::seCross(X1, X2, {{long_.lengthscales(), long_.variance()}, {short_.lengthscales(), short_.variance()}},
                      K))
  {
    return K;
  }
  Eigen::MatrixXd Rl = detail::scaledSqDist(X1, X2, long_.lengthscales());
  const Eigen::MatrixXd Rs = detail::scaledSqDist(X1, X2, short_.lengthscales());
  const double vl = long_.variance(), vs = short_.variance();
  Rl.array() = vl * (-0.5 * Rl.array()).exp() + vs * (-0.5 * Rs.array()).exp();
  return Rl;
}

Eigen::VectorXd TwoScaleSeKernel::diag(const Eigen::MatrixXd& X) const
{
  return Eigen::VectorXd::Constant(X.rows(), long_.variance() + short_.variance());
}

Eigen::MatrixXd TwoScaleSeKernel::gram(KernelWorkspace& ws) const
{
  ws.terms.resize(2);
  ws.terms[0] = long_.gramFromRows(ws);
  ws.terms[1] = short_.gramFromRows(ws);
  return ws.terms[0] + ws.terms[1];
}

Eigen::VectorXd TwoScaleSeKernel::contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const
{
  if (ws.terms.size() != 2)
  {
    throw std::logic_error("TwoScaleSeKernel::contractGradient: call gram() first");
  }
  Eigen::VectorXd g(numParams());
  g << long_.contractTerm(ws.sq_diff, ws.terms[0], W), short_.contractTerm(ws.sq_diff, ws.terms[1], W);
  return g;
}

SpectralFeatures TwoScaleSeKernel::spectralFeatures(int M, std::mt19937& rng) const
{
  const double vl = long_.variance(), vs = short_.variance();
  int ml = static_cast<int>(std::lround(M * vl / (vl + vs)));
  ml = std::min(std::max(ml, 1), std::max(M - 1, 1));
  const int ms = std::max(M - ml, 1);
  const SpectralFeatures a = long_.spectralFeatures(ml, rng);
  const SpectralFeatures b = short_.spectralFeatures(ms, rng);
  SpectralFeatures f;
  f.frequencies.resize(ml + ms, dimension());
  f.frequencies << a.frequencies, b.frequencies;
  f.phases.resize(ml + ms);
  f.phases << a.phases, b.phases;
  f.amplitudes.resize(ml + ms);
  f.amplitudes << a.amplitudes, b.amplitudes;
  return f;
}

}  // namespace gp
}  // namespace active_jammer_localization
