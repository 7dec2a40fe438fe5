// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_MODEL_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_MODEL_H

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/grid_geometry.h"
#include "active_jammer_localization/world/scenario.h"

namespace octomap
{
class OcTree;
}

namespace active_jammer_localization
{
namespace world
{
class WorldModel;
}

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

/**
 * @brief Built-in RSS model for scenarios without a ray-traced field: log-distance path loss plus a per-wall
 *        penetration loss counted by walking the OctoMap voxels of the tx -> rx ray
 *        (octomap::OcTree::computeRayKeys). Works with any building model the world module can voxelise.
 */
class PropagationModel
{
public:
  /**
   * @param[in] params model parameters
   * @param[in] buildings building OctoMap (occupied voxels are walls); null = open space (no wall loss)
   * @throw std::invalid_argument when frequency, d0 or the exponent is not positive, or wall loss/max_walls < 0
   */
  PropagationModel(const PropagationParams& params, std::shared_ptr<const octomap::OcTree> buildings);

  /** @brief Free-space path loss at distance d [m] -> [dB] (Friis, isotropic antennas), d clamped to >= 1 mm. */
  double freeSpaceLossDb(double distance_m) const;
  /** @brief Log-distance path loss without walls [dB]. */
  double pathLossDb(double distance_m) const;
  /** @brief Number of obstacles (occupied voxel runs) on the straight segment from -> to (map frame, [m]). */
  int wallCount(const std::array<double, 3>& from, const std::array<double, 3>& to) const;
  /** @brief Received power at tx distance distance_m [m] behind `walls` obstacles (capped at max_walls) [dBm]. */
  double rssFromGeometry(double distance_m, int walls) const;
  /** @brief Received power at the map-frame point p [m] -> [dBm]. */
  double rss(const std::array<double, 3>& p) const;

  /**
   * @brief The model's field on a grid: rss at every free cell centre at ground_z + receiver_height_m, NaN in
   *        obstacles, values below floor_dbm (when given) raised to it, like a ray-traced field.
   * @throw std::invalid_argument when obstacle.size() != geometry.cellCount()
   */
  FieldMap makeField(const world::GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle,
                     double ground_z, std::optional<double> floor_dbm = std::nullopt) const;

  /** @brief makeField() on the world's grid, obstacles, ground and octree, with the scenario's floor. */
  static FieldMap makeField(const world::WorldModel& world, const PropagationParams& params);

  const PropagationParams& params() const { return params_; }

private:
  PropagationParams params_;
  std::shared_ptr<const octomap::OcTree> buildings_;
  double fspl_d0_db_ = 0.0;
};

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_MODEL_H
