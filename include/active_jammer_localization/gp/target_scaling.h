// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H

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

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_TARGET_SCALING_H
