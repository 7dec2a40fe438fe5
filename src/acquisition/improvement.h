// SPDX-License-Identifier: BSD-3-Clause
// Private: what ExpectedImprovement and ProbabilityOfImprovement share (not installed).
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace acquisition
{
namespace detail
{
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

inline double normalCdf(double z)
{
  return 0.5 * std::erfc(-z * kInvSqrt2);
}

/** @return xi [dB] @throw std::invalid_argument naming who when xi is not finite */
inline double finiteXi(double xi, const char* who)
{
  if (!std::isfinite(xi))
  {
    throw std::invalid_argument(std::string(who) + ": xi must be finite");
  }
  return xi;
}

/** @brief True when sigma is negligible against the improvement d (then the closed forms' limits apply). */
inline bool noSpread(double d, double sd)
{
  return sd <= 1e-12 * std::max(1.0, std::abs(d));
}

/**
 * @brief out(i) = f(d_i, sigma_i) with d_i = mean(i) - y*, y* = best reading + xi (the largest mean without
 *        readings), sigma_i = sqrt(max(variance(i), 0)).
 */
template <typename F>
Eigen::VectorXd improvementMap(const gp::GpRegressor& gp, const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                               double xi, F f)
{
  const double best = gp.size() ? gp.bestObserved() + xi : mean.maxCoeff();
  Eigen::VectorXd out(mean.size());
  for (Eigen::Index i = 0; i < mean.size(); ++i)
  {
    out(i) = f(mean(i) - best, std::sqrt(std::max(variance(i), 0.0)));
  }
  return out;
}

}  // namespace detail
}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_H
