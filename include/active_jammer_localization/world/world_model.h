// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_WORLD_MODEL_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_WORLD_MODEL_H

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"
#include "active_jammer_localization/world/scenario.h"

namespace octomap
{
class OcTree;
}
namespace mrpt
{
namespace maps
{
class COccupancyGridMap2D;
}
}  // namespace mrpt

namespace active_jammer_localization
{
namespace world
{
/** @brief Which building-height feature z the GP gets (DESIGN.md: raw height is 0 on every free cell). */
enum class HeightFeature
{
  NeighbourhoodMax,  //!< max building height within height_feature_radius_m of the cell centre (default)
  Blurred,           //!< Gaussian blur of the height raster, sigma = height_feature_radius_m / 2
  Literal            //!< the paper's literal building height of the cell (0 on free cells)
};

/** @brief Options of the world model; defaults follow SCENARIO_FORMAT.md and DESIGN.md. */
struct WorldParams
{
  /** @brief A cell is an obstacle when its building height exceeds this [m] (SCENARIO_FORMAT.md: 0.5). */
  double obstacle_min_height_m = 0.5;
  /** @brief GP height feature, see HeightFeature. */
  HeightFeature height_feature = HeightFeature::NeighbourhoodMax;
  /** @brief Radius of the NeighbourhoodMax disc, 2 sigma of the Blurred kernel [m]. */
  double height_feature_radius_m = 10.0;
  /**
   * @brief Share of a cell's voxel columns that must have a roof above ground + obstacle_min_height_m for a
   *        projected cell to be an obstacle, (0,1]. 0.5 matches heights.csv's centre sampling best; a tiny value
   *        (e.g. 1e-6) marks every cell a building touches.
   */
  double projection_min_cover = 0.5;
  /** @brief OctoMap voxel size [m]; 0 = half the grid resolution (2x2 voxel columns per cell). */
  double octree_resolution_m = 0.0;
  /** @brief Ground elevation in the map frame for mesh/.bt/.osm models [m]; NaN = lowest point of the model. */
  double ground_z_m = std::numeric_limits<double>::quiet_NaN();
  /** @brief Footprint height for .osm buildings without `height` or `building:levels` tags [m]. */
  double osm_default_height_m = 10.0;
  /** @brief Height of one `building:levels` level for .osm buildings [m]. */
  double osm_level_height_m = 3.0;
  /** @brief Build the 3D OctoMap (set false when only the 2D grid is needed; octree() is then null). */
  bool build_octree = true;
};

/**
 * @brief The world of one scenario: the OctoMap building model, its projection into a 2D obstacle grid
 *        (an MRPT COccupancyGridMap2D and a plain mask), the per-cell building-height raster, the feasible
 *        set F and the GP input features.
 *
 * Obstacles come from heights.csv when the scenario has one (SCENARIO_FORMAT.md), else from projecting the
 * OctoMap built from `buildings` (.ply/.obj mesh, .bt/.ot OctoMap, .osm footprints): a cell is an obstacle
 * when at least projection_min_cover of its voxel columns have occupied voxels reaching higher than
 * ground + obstacle_min_height_m (see cellHeightsFromColumns()).
 * Heights from a projection are quantised to the voxel size. Immutable after construction; cheap to move.
 */
class WorldModel
{
public:
  /** @brief An empty world (0 x 0 grid); use the static factories. Copies share the immutable octree/grid. */
  WorldModel();

  /**
   * @brief Build the world of a parsed scenario (reads heights.csv and/or the building model).
   * @throw ScenarioError on malformed rasters (file + line), unreadable/empty meshes, a .osm file without
   *        `geo_origin` or a build without libosmium, or when F is empty
   */
  static WorldModel fromScenario(const Scenario& scenario, const WorldParams& params = WorldParams());

  /** @brief loadScenario() + fromScenario(). @throw ScenarioError */
  static WorldModel load(const std::string& dir_or_yaml, const WorldParams& params = WorldParams());

  /**
   * @brief Project an OctoMap into a world on the given grid (grid_map's GridMapOctomapConverter style).
   *
   * ground = params.ground_z_m, or the lowest occupied voxel when NaN. The octree is copied into out.
   * out.scenario() holds only the geometry (name "octomap").
   * @return false (out untouched) when the geometry is invalid (nx, ny or resolution not positive) or no
   *         cell is free
   */
  static bool fromOctomap(const octomap::OcTree& tree, const GridGeometry& geometry, const WorldParams& params,
                          WorldModel& out);

  const Scenario& scenario() const { return scenario_; }
  const WorldParams& params() const { return params_; }
  const GridGeometry& geometry() const { return scenario_.grid; }

  /** @brief One entry per cell in raster order (j outer, i inner); 1 = obstacle. */
  const std::vector<std::uint8_t>& obstacleMask() const { return obstacle_; }
  /** @brief Building height above ground per cell in raster order [m]; 0 on open ground. */
  const std::vector<float>& heights() const { return heights_; }
  /** @brief True when the cell is inside the grid and an obstacle. */
  bool isObstacle(const Cell& c) const { return geometry().contains(c) && obstacle_[geometry().linear(c)] != 0; }

  const FeasibleSet& feasibleSet() const { return feasible_; }

  /**
   * @brief Normalised height feature of a grid cell: min-max normalised over F to [0,1] (all 0 when constant on
   *        F), clamped to [0,1] for cells outside F. @throw std::out_of_range when c is outside the grid
   */
  double heightFeatureAt(const Cell& c) const;

  /**
   * @brief GP input of a cell: [px, py, z] with px = (x - origin_x) / L, py = (y - origin_y) / L at the cell
   *        centre, L = featureLengthScale(), and z = heightFeatureAt(c). @throw std::out_of_range
   */
  Eigen::RowVector3d featuresOf(const Cell& c) const;
  /** @brief |F| x 3 GP inputs, rows in F order. */
  Eigen::MatrixXd gpFeatures() const;
  /** @brief L = max(grid width, grid height) [m]: a distance in normalised px/py units times L is metres. */
  double featureLengthScale() const;

  /** @brief 3D building model (voxels of octreeResolution()), or null when params.build_octree was false. */
  std::shared_ptr<const octomap::OcTree> octree() const { return octree_; }
  /** @brief Ground elevation the model was built/projected with [m] (map frame). */
  double groundZ() const { return ground_z_; }

  /**
   * @brief The obstacle grid as an MRPT occupancy grid. Cells store P(free): 0 on obstacles, 1 on free cells
   *        (compare with a threshold, e.g. getCell() < 0.5 = obstacle). Same nx, ny and resolution as
   *        geometry(); MRPT snaps its x/y origin to a multiple of the resolution, so use geometry() for the
   *        exact origin.
   */
  const mrpt::maps::COccupancyGridMap2D& occupancyGrid() const { return *grid_; }

  /** @brief Wall-clock time of each load stage, in order [s]. */
  std::vector<std::pair<std::string, double>> stageTimings() const { return timings_; }
  /** @brief Number of 8-connected obstacle components (buildings). */
  int buildingCount() const { return building_count_; }
  /** @brief Share of obstacle cells in the grid [0,1]. */
  double obstacleShare() const;
  /** @brief Non-fatal issues found while loading (scenario warnings, mesh/heights disagreement). */
  const std::vector<std::string>& warnings() const { return warnings_; }

private:
  /** @brief Fill everything derived from obstacle_ and heights_ (F, features, MRPT grid, components). */
  void finish();

  Scenario scenario_;
  WorldParams params_;
  std::vector<std::uint8_t> obstacle_;
  std::vector<float> heights_;
  FeasibleSet feasible_;
  std::vector<double> feature_raster_;  // normalised feature per cell (raster order)
  std::shared_ptr<const octomap::OcTree> octree_;
  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid_;
  double ground_z_ = 0.0;
  std::vector<std::pair<std::string, double>> timings_;
  int building_count_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_WORLD_MODEL_H
