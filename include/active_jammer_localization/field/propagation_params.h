// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_PARAMS_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_PARAMS_H

#include <array>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace field
{
/**
 * @brief Parameters of the built-in propagation model (log-distance path loss + per-wall penetration loss).
 *
 * rss(d, n) = tx_power_dbm - FSPL(d0) - 10 * path_loss_exponent * log10(max(d, d0) / d0) - n * wall_loss_db,
 * FSPL(d0) = 20 log10(4 pi d0 / lambda), lambda = c / frequency_hz, with n the number of obstacles (runs of
 * occupied OctoMap voxels) the straight tx -> rx segment crosses, capped at max_walls.
 */
struct PropagationParams
{
  std::array<double, 3> tx_position{{0.0, 0.0, 3.0}};  //!< jammer, map frame [m]
  double tx_power_dbm = 30.0;                           //!< EIRP [dBm]
  double frequency_hz = 1575.42e6;                      //!< carrier [Hz] (GPS L1)
  double path_loss_exponent = 2.0;                      //!< gamma; 2 = free space
  double reference_distance_m = 1.0;                    //!< d0, free space up to here [m]
  double wall_loss_db = 20.0;                           //!< loss per obstacle crossed [dB] (two facades)
  int max_walls = 3;                                    //!< walls beyond this add no further loss
  double receiver_height_m = 1.5;                       //!< receiver above ground [m]

  /** @brief Position, power and frequency of a true jammer, receiver height of the scenario; the rest default. */
  static PropagationParams fromScenario(const world::Scenario& scenario, const Jammer& jammer);
};

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_PARAMS_H
