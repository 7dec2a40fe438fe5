// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_MODEL_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_PROPAGATION_MODEL_H

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/propagation_params.h"
#include "active_jammer_localization/world/grid_geometry.h"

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
