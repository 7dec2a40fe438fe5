// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace active_jammer_localization
{
namespace localization
{
int bestObservedIndex(const std::vector<double>& readings)
{
  int best = -1;
  for (std::size_t i = 0; i < readings.size(); ++i)
    if (std::isfinite(readings[i]) && (best < 0 || readings[i] > readings[best]))
      best = static_cast<int>(i);
  return best;
}

int meanArgmax(const Eigen::VectorXd& mean)
{
  int best = -1;
  for (Eigen::Index i = 0; i < mean.size(); ++i)
    if (std::isfinite(mean[i]) && (best < 0 || mean[i] > mean[best]))
      best = static_cast<int>(i);
  return best;
}

double cellError(const world::GridGeometry& geometry, const world::Cell& c, double jammer_x, double jammer_y)
{
  return std::hypot(geometry.centerX(c.i) - jammer_x, geometry.centerY(c.j) - jammer_y);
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

}  // namespace localization
}  // namespace active_jammer_localization
