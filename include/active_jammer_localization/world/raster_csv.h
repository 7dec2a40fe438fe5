// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_RASTER_CSV_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_RASTER_CSV_H

#include <string>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief Read an ajl-scenario/1 raster CSV (`x,y,<value_column>`, one row per cell, j outer, i inner).
 *
 * The header must be exactly `x,y,<value_column>` (spaces and a trailing CR are tolerated). Each row's x,y
 * must equal the cell centre to 1e-3 m. Values `nan`/`NaN` are accepted only when allow_nan is true.
 * @param[in] path CSV file
 * @param[in] geometry grid the raster must match
 * @param[in] value_column expected name of the third column, e.g. "height_m" or "rss_dbm"
 * @param[in] allow_nan accept NaN values (field.csv: NaN inside obstacles)
 * @return geometry.cellCount() values in raster order
 * @throw ScenarioError naming the file and line: missing file, bad header, wrong column count, unparsable
 *        number, x/y off the grid, NaN/inf where not allowed, too few or too many rows
 */
std::vector<double> readRasterCsv(const std::string& path, const GridGeometry& geometry,
                                  const std::string& value_column, bool allow_nan);

/**
 * @brief Write a raster CSV in the same format (for tests, tools and generators).
 * @throw ScenarioError when the file cannot be written or values.size() != geometry.cellCount()
 */
void writeRasterCsv(const std::string& path, const GridGeometry& geometry, const std::string& value_column,
                    const std::vector<double>& values);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_RASTER_CSV_H
