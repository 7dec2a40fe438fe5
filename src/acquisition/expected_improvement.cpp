// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/expected_improvement.h"

#include <algorithm>
#include <cmath>

namespace active_jammer_localization
{
namespace acquisition
{
double ExpectedImprovement::value(double d, double sigma) const
{
  constexpr double kInvSqrt2Pi = 0.39894228040143267794;
  if (noSpread(d, sigma))
  {
    return std::max(d, 0.0);
  }
  const double z = d / sigma;
  return d * normalCdf(z) + sigma * kInvSqrt2Pi * std::exp(-0.5 * z * z);
}

}  // namespace acquisition
}  // namespace active_jammer_localization
