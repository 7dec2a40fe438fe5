// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/propagation_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <octomap/OcTree.h>

#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace field
{
namespace
{
constexpr double kSpeedOfLight = 299792458.0;  // [m/s]
constexpr double kPi = 3.14159265358979323846;
}  // namespace

PropagationModel::PropagationModel(const PropagationParams& params, std::shared_ptr<const octomap::OcTree> buildings)
  : params_(params), buildings_(std::move(buildings))
{
  if (!(params_.frequency_hz > 0.0) || !(params_.reference_distance_m > 0.0) || !(params_.path_loss_exponent > 0.0))
    throw std::invalid_argument("PropagationModel: frequency_hz, reference_distance_m and path_loss_exponent "
                                "must be > 0");
  if (!(params_.wall_loss_db >= 0.0) || params_.max_walls < 0)
    throw std::invalid_argument("PropagationModel: wall_loss_db and max_walls must be >= 0");
  fspl_d0_db_ = freeSpaceLossDb(params_.reference_distance_m);
}

double PropagationModel::freeSpaceLossDb(double distance_m) const
{
  const double lambda = kSpeedOfLight / params_.frequency_hz;
  return 20.0 * std::log10(4.0 * kPi * std::max(distance_m, 1e-3) / lambda);
}

double PropagationModel::pathLossDb(double distance_m) const
{
  const double d = std::max(distance_m, params_.reference_distance_m);
  return fspl_d0_db_ + 10.0 * params_.path_loss_exponent * std::log10(d / params_.reference_distance_m);
}

int PropagationModel::wallCount(const std::array<double, 3>& from, const std::array<double, 3>& to) const
{
  if (!buildings_)
    return 0;
  const octomap::point3d a(static_cast<float>(from[0]), static_cast<float>(from[1]), static_cast<float>(from[2]));
  const octomap::point3d b(static_cast<float>(to[0]), static_cast<float>(to[1]), static_cast<float>(to[2]));
  octomap::KeyRay ray;
  if (!buildings_->computeRayKeys(a, b, ray))
    return 0;  // outside the octree's addressable range: nothing to cross
  // computeRayKeys leaves out the end voxel; the receiver sits in a free cell, so that voxel is free anyway.
  int walls = 0;
  bool inside = false;
  for (const octomap::OcTreeKey& key : ray)
  {
    const octomap::OcTreeNode* node = buildings_->search(key);
    const bool occupied = node != nullptr && buildings_->isNodeOccupied(node);
    if (occupied && !inside)
      ++walls;  // one run of occupied voxels = one obstacle crossed
    inside = occupied;
  }
  return walls;
}

double PropagationModel::rss(const std::array<double, 3>& p) const
{
  const auto& t = params_.tx_position;
  const double d = std::sqrt((p[0] - t[0]) * (p[0] - t[0]) + (p[1] - t[1]) * (p[1] - t[1]) +
                             (p[2] - t[2]) * (p[2] - t[2]));
  return rssFromGeometry(d, wallCount(t, p));
}

double PropagationModel::rssFromGeometry(double distance_m, int walls) const
{
  return params_.tx_power_dbm - pathLossDb(distance_m) - std::min(walls, params_.max_walls) * params_.wall_loss_db;
}

FieldMap PropagationModel::makeField(const world::GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle,
                                     double ground_z, std::optional<double> floor_dbm) const
{
  if (obstacle.size() != geometry.cellCount())
    throw std::invalid_argument("PropagationModel::makeField: obstacle mask size does not match the grid");
  std::vector<double> v(geometry.cellCount(), std::numeric_limits<double>::quiet_NaN());
  const double z = ground_z + params_.receiver_height_m;
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    if (obstacle[k] != 0)
      continue;
    const world::Cell c = geometry.cellOfLinear(k);
    const double r = rss({geometry.centerX(c.i), geometry.centerY(c.j), z});
    v[k] = floor_dbm ? std::max(r, *floor_dbm) : r;
  }
  return FieldMap(geometry, obstacle, std::move(v));
}

FieldMap PropagationModel::makeField(const world::WorldModel& world, const PropagationParams& params)
{
  const PropagationModel model(params, world.octree());
  return model.makeField(world.geometry(), world.obstacleMask(), world.groundZ(),
                         world.scenario().measurement.floor_dbm);
}

}  // namespace field
}  // namespace active_jammer_localization
