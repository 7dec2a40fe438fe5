// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_GRID_GEOMETRY_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_GRID_GEOMETRY_H

#include <cmath>
#include <cstddef>

namespace active_jammer_localization
{
namespace world
{
/** @brief Integer cell coordinates: i along x, j along y (ajl-scenario/1). */
struct Cell
{
  int i = 0;
  int j = 0;
  bool operator==(const Cell& o) const { return i == o.i && j == o.j; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

/**
 * @brief Geometry of the 2D grid G: origin of the lower-left corner of cell (0,0), cell size, cell counts.
 *
 * Linear index = j * nx + i (y index outer, x index inner), the raster order of ajl-scenario/1.
 */
struct GridGeometry
{
  double resolution = 2.0;  //!< cell size [m/cell]
  double origin_x = 0.0;    //!< map-frame x of the lower-left corner of cell (0,0) [m]
  double origin_y = 0.0;    //!< map-frame y of the lower-left corner of cell (0,0) [m]
  int nx = 0;               //!< cells along x
  int ny = 0;               //!< cells along y

  std::size_t cellCount() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  bool contains(const Cell& c) const { return c.i >= 0 && c.j >= 0 && c.i < nx && c.j < ny; }
  std::size_t linear(const Cell& c) const { return static_cast<std::size_t>(c.j) * nx + c.i; }
  Cell cellOfLinear(std::size_t k) const { return Cell{static_cast<int>(k % nx), static_cast<int>(k / nx)}; }
  /** @brief Map-frame x of the centre of column i [m]. */
  double centerX(int i) const { return origin_x + (i + 0.5) * resolution; }
  /** @brief Map-frame y of the centre of row j [m]. */
  double centerY(int j) const { return origin_y + (j + 0.5) * resolution; }
  /**
   * @brief Cell holding the map-frame point (x, y) [m]; may lie outside the grid (check contains()). A point more
   *        than 2^30 cells away, or NaN, gives index -1 (outside): converting it to int would be undefined.
   */
  Cell cellAt(double x, double y) const
  {
    return Cell{cellIndex((x - origin_x) / resolution), cellIndex((y - origin_y) / resolution)};
  }
  double width() const { return nx * resolution; }   //!< [m]
  double height() const { return ny * resolution; }  //!< [m]

private:
  static int cellIndex(double cells)
  {
    const double f = std::floor(cells);
    return f >= -1073741824.0 && f <= 1073741824.0 ? static_cast<int>(f) : -1;  // false for NaN
  }
};

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_GRID_GEOMETRY_H
