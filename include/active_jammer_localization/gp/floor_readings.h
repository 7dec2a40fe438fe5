// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_FLOOR_READINGS_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_FLOOR_READINGS_H

#include <optional>

#include <Eigen/Dense>

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Heteroscedastic noise for readings at the receiver floor (scenario measurement.floor_dbm).
 *
 * A reading y <= floor_dbm + band_db says "the jammer is weak here", not how weak; it gets noise scale
 * noise_factor (its white-noise variance is noise_factor * s_n^2). See docs/GP.md for the measured effect.
 */
struct FloorNoiseParams
{
  double band_db = 3.2;        //!< ~2 sigma of the 2.5 dB^2 measurement noise [dB]
  double noise_factor = 10.0;  //!< noise-variance multiplier of floor readings [-]
};

/** @brief true where y <= floor + band (all false without a floor). */
Eigen::Array<bool, Eigen::Dynamic, 1> floorMask(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                                 const FloorNoiseParams& params = FloorNoiseParams());

/** @brief true when y <= floor + band [dBm] (false without a floor). */
bool isFloorReading(double y, std::optional<double> floor_dbm, const FloorNoiseParams& params = FloorNoiseParams());

/** @brief Noise scale of one reading y [dBm]: params.noise_factor for a floor reading, else 1. */
double floorNoiseScale(double y, std::optional<double> floor_dbm, const FloorNoiseParams& params = FloorNoiseParams());

/** @brief Per-reading noise scales for GpRegressor: floorNoiseScale() of every reading. */
Eigen::VectorXd floorNoiseScale(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                const FloorNoiseParams& params = FloorNoiseParams());

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_FLOOR_READINGS_H
