// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H

#include <algorithm>
#include <cmath>

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Affine standardisation of the targets: y_std = (y - offset) / scale (scale > 0).
 *
 * GpRegressor sets offset = mean(y), scale = std(y) (population std, as scikit-learn's normalize_y)
 * at every full fit(); addPoints() keeps them fixed.
 */
struct TargetScaling
{
  double offset = 0.0;  //!< [dBm]
  double scale = 1.0;   //!< [dB]
};

/**
 * @brief The standardisation rule (GpRegressor::fit() and the merged readings of BoundedGpSurrogate): offset = the
 *        readings' mean, scale = their population std, or 1 for fewer than 2 readings or a std ~ 0.
 * @param[in] n readings; mean [dBm]; sd population std [dB]
 * @param[out] constant set to whether n >= 2 readings were (numerically) constant (may be null)
 */
inline TargetScaling standardScaling(long n, double mean, double sd, bool* constant = nullptr)
{
  TargetScaling s;
  s.offset = mean;
  const bool spread = n >= 2 && sd > 1e-12 * std::max(1.0, std::abs(mean));
  s.scale = spread ? sd : 1.0;
  if (constant)
    *constant = n >= 2 && !spread;
  return s;
}

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H
