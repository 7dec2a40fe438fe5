// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/normalization.h"

#include <cmath>
#include <limits>

namespace active_jammer_localization
{
namespace acquisition
{
Eigen::VectorXd normalizeMinMax(const Eigen::VectorXd& values)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    if (std::isfinite(values(i)))
    {
      lo = std::min(lo, values(i));
      hi = std::max(hi, values(i));
    }
  }
  Eigen::VectorXd out(values.size());
  if (!(hi >= lo) || hi - lo <= 1e-12 * std::max(1.0, std::abs(hi)))
  {
    out.setConstant(0.5);  // constant (or empty) map: neutral
    for (Eigen::Index i = 0; i < values.size(); ++i)
    {
      if (!std::isfinite(values(i)))
      {
        out(i) = 0.0;
      }
    }
    return out;
  }
  const double inv = 1.0 / (hi - lo);
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    out(i) = std::isfinite(values(i)) ? (values(i) - lo) * inv : 0.0;
  }
  return out;
}

Eigen::Index argmax(const Eigen::VectorXd& values)
{
  Eigen::Index best = -1;
  double bv = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    if (std::isfinite(values(i)) && (best < 0 || values(i) > bv))
    {
      best = i;
      bv = values(i);
    }
  }
  return best;
}

}  // namespace acquisition
}  // namespace active_jammer_localization
