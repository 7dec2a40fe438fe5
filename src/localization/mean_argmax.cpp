// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/mean_argmax.h"

#include <cmath>

namespace active_jammer_localization
{
namespace localization
{
int meanArgmax(const Eigen::VectorXd& mean)
{
  int best = -1;
  for (Eigen::Index i = 0; i < mean.size(); ++i)
    if (std::isfinite(mean[i]) && (best < 0 || mean[i] > mean[best]))
      best = static_cast<int>(i);
  return best;
}

}  // namespace localization
}  // namespace active_jammer_localization
