// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/probability_of_improvement.h"

namespace active_jammer_localization
{
namespace acquisition
{
double ProbabilityOfImprovement::value(double d, double sigma) const
{
  if (noSpread(d, sigma))
  {
    return d > 0.0 ? 1.0 : 0.0;
  }
  return normalCdf(d / sigma);
}

}  // namespace acquisition
}  // namespace active_jammer_localization
