// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_BUILDING_MODEL_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_BUILDING_MODEL_H

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"

namespace octomap
{
class OcTree;
}

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief 2.5D building model at voxel resolution: the roof elevation of each OctoMap voxel column.
 *
 * Columns are aligned with the OctoMap key grid (column k covers [ (key_x + k) * res, ... + res ) with
 * key_x = floor(min_x / res)), so every column maps to exactly one stack of voxels. NaN = no building.
 */
struct ColumnRaster
{
  double resolution = 1.0;  //!< voxel size [m]
  int key_x0 = 0;           //!< floor(x / resolution) of column 0 (may be negative)
  int key_y0 = 0;           //!< floor(y / resolution) of row 0
  int nx = 0;
  int ny = 0;
  std::vector<float> top;   //!< roof elevation, map frame [m], NaN = free; raster order (row outer)

  double centerX(int i) const { return (key_x0 + i + 0.5) * resolution; }
  double centerY(int j) const { return (key_y0 + j + 0.5) * resolution; }
  /** @brief First column index >= x: ceil(x) clamped to [0, n] in double, so a far vertex cannot overflow the int;
   *         n (no column) for NaN. */
  static int firstIndex(double x, int n);
  /** @brief Last column index <= x: floor(x) clamped to [-1, n - 1]; -1 for NaN. first > last means no column. */
  static int lastIndex(double x, int n);
  /** @brief Empty raster of NaN covering the area of the grid.
   *  @throw std::invalid_argument when columnRasterProblem(geometry, resolution) is not empty */
  static ColumnRaster covering(const GridGeometry& geometry, double resolution);
};

/** @brief Most columns a ColumnRaster may have: a 10^8-cell grid (loadScenario's limit) at 2 x 2 voxels per cell. */
constexpr double kMaxColumns = 4e8;

/**
 * @brief Why voxel columns of `resolution` [m] cannot cover the grid, or "" when they can: the voxel size is not
 *        positive and finite, a column key would be beyond +-2^30 (origin too far from 0 for the voxel size), or
 *        the raster would exceed kMaxColumns (voxels far smaller than the cells).
 */
std::string columnRasterProblem(const GridGeometry& geometry, double resolution);

/** @brief Columns from a per-cell height raster: each column takes ground_z + height of the cell of its centre. */
ColumnRaster columnsFromHeights(const GridGeometry& geometry, const std::vector<float>& heights,
                                double resolution, double ground_z);

/**
 * @brief Columns from a triangle mesh (.ply, .obj, anything Assimp reads): z-buffer of the highest surface
 *        above each column centre over the grid area (walls and bottoms do not raise a column).
 * @param[out] min_z lowest vertex z of the mesh [m] (the default ground)
 * @throw ScenarioError when the file cannot be read or holds no triangles
 */
ColumnRaster columnsFromMesh(const std::string& path, const GridGeometry& geometry, double resolution,
                             double& min_z);

/** @brief Options for reading .osm footprints. */
struct OsmParams
{
  std::array<double, 2> geo_origin{{0.0, 0.0}};  //!< [lat, lon] of the map-frame origin [deg]
  double default_height_m = 10.0;                 //!< height without `height`/`building:levels` [m]
  double level_height_m = 3.0;                    //!< per `building:levels` [m]
  double ground_z = 0.0;                          //!< footprint base elevation [m]
};

/** @brief True when this build reads .osm files (libosmium found at build time). */
bool osmSupported();

/**
 * @brief Columns from OpenStreetMap building footprints (ways and multipolygons tagged `building`), projected
 *        to local ENU around geo_origin; inner rings (courtyards) stay free.
 * @throw ScenarioError when the file cannot be read or libosmium was not available at build time
 */
ColumnRaster columnsFromOsm(const std::string& path, const GridGeometry& geometry, double resolution,
                            const OsmParams& params);

/** @brief Extrude columns into an OctoMap: voxels from ground_z up to each column's top are occupied. */
std::unique_ptr<octomap::OcTree> octreeFromColumns(const ColumnRaster& columns, double ground_z);

/** @brief Read a .bt (binary) or .ot (full) OctoMap. @throw ScenarioError when unreadable or not an OcTree */
std::unique_ptr<octomap::OcTree> readOctomapFile(const std::string& path);

/** @brief Lowest z of any occupied leaf [m], or NaN when the tree has none. */
double lowestOccupiedZ(const octomap::OcTree& tree);

/**
 * @brief Per-cell building heights from voxel columns: the k-th highest roof (minus ground_z, 0 for a free
 *        column) among the columns whose centres lie in the cell, k = max(1, ceil(min_cover * columns in cell)).
 *
 * A cell is then an obstacle (height > h) exactly when at least a min_cover share of its columns has a roof
 * above ground + h. min_cover = 0.5 approximates centre sampling (what heights.csv holds); min_cover -> 0
 * marks every cell a building touches.
 * @return building height per cell [m], raster order
 */
std::vector<float> cellHeightsFromColumns(const ColumnRaster& columns, const GridGeometry& geometry, double ground_z,
                                          double min_cover);

/**
 * @brief Project an OctoMap onto a grid (grid_map fromOctomap style): the roof of every voxel column (top of
 *        its highest occupied leaf), then cellHeightsFromColumns() at the tree's resolution.
 * @return building height per cell [m], raster order
 */
std::vector<float> projectOctomap(const octomap::OcTree& tree, const GridGeometry& geometry, double ground_z,
                                  double min_cover = 0.5);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_BUILDING_MODEL_H
