// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_FIELD_MAP_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_FIELD_MAP_H

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace field
{
/** @brief What FieldMap::load does with a NaN in a free cell (inf is always a malformed value). */
enum class NanInFree
{
  kReject,  //!< an error naming file and line (the format allows NaN only inside obstacles)
  kFloor    //!< the floor (or, without one, the lowest finite value of the file), counted in filledCells()
};

/**
 * @brief The true received jammer power f(x) on the grid G: one value per cell, NaN inside obstacles.
 *
 * Values are the received power at receiver height [dBm] (SCENARIO_FORMAT.md `field.csv`). Every free cell
 * holds a finite value; asking for a cell off the grid or inside an obstacle is an error, never a silent
 * value. Immutable after construction.
 */
class FieldMap
{
public:
  FieldMap() = default;

  /**
   * @brief Wrap a raster.
   * @param[in] geometry grid geometry
   * @param[in] obstacle one entry per cell in raster order (j outer, i inner), non-zero = obstacle
   * @param[in] rss_dbm one value per cell in raster order [dBm]; NaN allowed (and stored) only in obstacles
   * @throw std::invalid_argument on a size mismatch or a non-finite value in a free cell (names the cell)
   */
  FieldMap(const world::GridGeometry& geometry, std::vector<std::uint8_t> obstacle, std::vector<double> rss_dbm);

  /**
   * @brief Read a `field.csv` (header `x,y,rss_dbm`, nx*ny rows, x,y checked against the grid to 1e-3 m).
   * @param[in] path CSV file
   * @param[in] geometry grid the raster must match
   * @param[in] obstacle obstacle mask of the grid (raster order); NaN is accepted only in these cells
   * @param[in] nan_in_free NaN in a free cell: an error, or the floor (the evaluation's lenient reading)
   * @param[in] floor_dbm receiver floor [dBm] used by NanInFree::kFloor; absent = lowest finite value
   * @throw world::ScenarioError (a std::runtime_error) naming the file and line: missing file, bad header,
   *        malformed row, x/y off the grid, too few/many rows, NaN or inf in a free cell (kReject), no finite
   *        value at all (kFloor without a floor)
   * @throw std::invalid_argument when obstacle.size() != geometry.cellCount()
   */
  static FieldMap load(const std::string& path, const world::GridGeometry& geometry,
                       const std::vector<std::uint8_t>& obstacle, NanInFree nan_in_free = NanInFree::kReject,
                       std::optional<double> floor_dbm = std::nullopt);

  /** @brief Write `field.csv` (NaN in obstacles). @throw world::ScenarioError when the file cannot be written */
  void save(const std::string& path) const;

  const world::GridGeometry& geometry() const { return geometry_; }
  /** @brief Obstacle mask, raster order (1 = obstacle). */
  const std::vector<std::uint8_t>& obstacleMask() const { return obstacle_; }
  /** @brief Received power per cell in raster order [dBm]; NaN in obstacles. */
  const std::vector<double>& values() const { return values_; }
  bool empty() const { return values_.empty(); }
  /** @brief Free cells whose NaN value load() replaced (NanInFree::kFloor); 0 otherwise. */
  std::size_t filledCells() const { return filled_cells_; }

  /** @brief True when c is on the grid and not an obstacle. */
  bool isFree(const world::Cell& c) const
  {
    return geometry_.contains(c) && obstacle_[geometry_.linear(c)] == 0;
  }

  /**
   * @brief True received power at a free cell [dBm].
   * @throw std::out_of_range when c is off the grid; std::invalid_argument when c is an obstacle
   */
  double rss(const world::Cell& c) const;

  /**
   * @brief True received power at the cell holding the map-frame point (x, y) [m] -> [dBm].
   * @throw std::out_of_range off the grid (or x, y not finite); std::invalid_argument inside an obstacle
   */
  double rssAt(double x, double y) const;

  /** @brief Cell of F with the highest value (first in F order on ties). @throw std::invalid_argument if F empty */
  world::Cell argmax(const world::FeasibleSet& feasible) const;

private:
  world::GridGeometry geometry_;
  std::vector<std::uint8_t> obstacle_;
  std::vector<double> values_;
  std::size_t filled_cells_ = 0;
};

using FieldMapPtr = std::shared_ptr<FieldMap>;
using FieldMapConstPtr = std::shared_ptr<const FieldMap>;

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_FIELD_MAP_H
