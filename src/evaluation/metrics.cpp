// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "active_jammer_localization/evaluation/assignment.h"

namespace active_jammer_localization
{
namespace evaluation
{
double nearestJammerDistance(const std::vector<field::Jammer>& jammers, double x, double y)
{
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const field::Jammer& j : jammers)
  {
    const double d = std::hypot(x - j.position[0], y - j.position[1]);
    if (!(d >= best))  // also takes the first one (best is NaN)
      best = d;
  }
  return best;
}

double estimateError(const localization::Estimate& estimate, const std::vector<field::Jammer>& jammers)
{
  if (!estimate.valid)
    return std::numeric_limits<double>::quiet_NaN();
  return nearestJammerDistance(jammers, estimate.x, estimate.y);
}

SetErrors setErrors(const std::vector<field::Jammer>& jammers, const std::vector<Eigen::Vector2d>& estimates,
                    double cutoff_m, double found_radius_m)
{
  SetErrors out;
  out.jammers = static_cast<int>(jammers.size());
  out.estimates = static_cast<int>(estimates.size());
  out.assigned.assign(jammers.size(), -1);
  const int larger = std::max(out.jammers, out.estimates);
  if (larger == 0)
    return out;  // both empty: 0
  Eigen::MatrixXd distance(out.jammers, out.estimates);
  for (int i = 0; i < out.jammers; ++i)
    for (int j = 0; j < out.estimates; ++j)
    {
      const field::Jammer& t = jammers[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& e = estimates[static_cast<std::size_t>(j)];
      distance(i, j) = std::hypot(t.position[0] - e[0], t.position[1] - e[1]);
    }
  const Eigen::MatrixXd cut = distance.cwiseMin(cutoff_m);
  out.assigned = optimalAssignment(cut);
  double sum = cutoff_m * (larger - std::min(out.jammers, out.estimates));
  for (int i = 0; i < out.jammers; ++i)
  {
    const int j = out.assigned[static_cast<std::size_t>(i)];
    if (j < 0)
      continue;
    sum += cut(i, j);
    if (distance(i, j) <= found_radius_m)
      out.found.push_back(i);
  }
  out.ospa_m = sum / larger;
  return out;
}

double quantile(std::vector<double> values, double q)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

Quantiles quantiles(const std::vector<double>& values)
{
  Quantiles out;
  out.count = static_cast<int>(std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); }));
  out.median = quantile(values, 0.5);
  out.q25 = quantile(values, 0.25);
  out.q75 = quantile(values, 0.75);
  return out;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
