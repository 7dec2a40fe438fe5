// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/world_model.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "active_jammer_localization/world/building_model.h"
#include "active_jammer_localization/world/height_feature.h"
#include "active_jammer_localization/world/raster_csv.h"

namespace active_jammer_localization
{
namespace world
{
namespace
{
class StageTimer
{
public:
  explicit StageTimer(std::vector<std::pair<std::string, double>>& out) : out_(out), t_(Clock::now()) {}
  void lap(const std::string& stage)
  {
    const auto now = Clock::now();
    out_.emplace_back(stage, std::chrono::duration<double>(now - t_).count());
    t_ = now;
  }

private:
  using Clock = std::chrono::steady_clock;
  std::vector<std::pair<std::string, double>>& out_;
  Clock::time_point t_;
};

std::string lowerExtension(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/** 8-connected obstacle components: diagonal neighbours belong to one building (dual of no corner cutting). */
int countObstacleComponents(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle)
{
  std::vector<char> seen(obstacle.size(), 0);
  std::vector<std::size_t> stack;
  int count = 0;
  for (std::size_t start = 0; start < obstacle.size(); ++start)
  {
    if (obstacle[start] == 0 || seen[start] != 0)
      continue;
    ++count;
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty())
    {
      const Cell c = g.cellOfLinear(stack.back());
      stack.pop_back();
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const Cell nb{c.i + di, c.j + dj};
          if (!g.contains(nb))
            continue;
          const std::size_t k = g.linear(nb);
          if (obstacle[k] != 0 && seen[k] == 0)
          {
            seen[k] = 1;
            stack.push_back(k);
          }
        }
    }
  }
  return count;
}

/** Cells where the columns' obstacles differ from the height raster's. */
std::size_t countDisagreements(const ColumnRaster& columns, const GridGeometry& g, const std::vector<float>& heights,
                               double ground_z, const WorldParams& p)
{
  const std::vector<float> mesh = cellHeightsFromColumns(columns, g, ground_z, p.projection_min_cover);
  std::size_t n = 0;
  for (std::size_t k = 0; k < mesh.size(); ++k)
    n += (mesh[k] > p.obstacle_min_height_m) != (heights[k] > p.obstacle_min_height_m) ? 1 : 0;
  return n;
}

double octreeResolution(const WorldParams& p, const GridGeometry& g)
{
  return p.octree_resolution_m > 0.0 ? p.octree_resolution_m : 0.5 * g.resolution;
}
}  // namespace

WorldModel::WorldModel() : grid_(std::make_shared<mrpt::maps::COccupancyGridMap2D>()) {}

WorldModel WorldModel::load(const std::string& dir_or_yaml, const WorldParams& params)
{
  std::vector<std::pair<std::string, double>> t;
  StageTimer timer(t);
  Scenario s = loadScenario(dir_or_yaml);
  timer.lap("scenario.yaml");
  WorldModel w = fromScenario(s, params);
  w.timings_.insert(w.timings_.begin(), t.begin(), t.end());
  return w;
}

WorldModel WorldModel::fromScenario(const Scenario& scenario, const WorldParams& params)
{
  const GridGeometry& g = scenario.grid;
  if (g.nx <= 0 || g.ny <= 0 || !(g.resolution > 0.0))
    throw ScenarioError(scenario.directory + "/scenario.yaml: key 'grid': invalid grid geometry");
  if (!(params.octree_resolution_m >= 0.0) || !(params.obstacle_min_height_m >= 0.0) ||
      !(params.projection_min_cover > 0.0 && params.projection_min_cover <= 1.0))
    throw std::invalid_argument("WorldParams: octree_resolution_m and obstacle_min_height_m must be >= 0, "
                                "projection_min_cover in (0, 1]");

  WorldModel w;
  w.scenario_ = scenario;
  w.params_ = params;
  w.warnings_ = scenario.warnings;
  StageTimer timer(w.timings_);
  const double res_o = octreeResolution(params, g);
  const bool uses_columns = !scenario.buildings_path.empty() || params.build_octree;
  if (const std::string problem = columnRasterProblem(g, res_o); uses_columns && !problem.empty())
    throw ScenarioError(scenario.file + ": key 'grid': " + problem + " (WorldParams::octree_resolution_m)");

  if (!scenario.heights_path.empty())
  {
    const std::vector<double> h = readRasterCsv(scenario.heights_path, g, "height_m", false);
    w.heights_.resize(h.size());
    std::size_t negative = 0;
    for (std::size_t k = 0; k < h.size(); ++k)
    {
      negative += h[k] < 0.0 ? 1 : 0;
      w.heights_[k] = static_cast<float>(std::max(0.0, h[k]));
    }
    if (negative > 0)
      w.warnings_.push_back(scenario.heights_path + ": " + std::to_string(negative) +
                            " negative heights clamped to 0");
    timer.lap("heights.csv");
  }

  std::unique_ptr<octomap::OcTree> tree;
  const bool have_heights = !w.heights_.empty();
  if (!scenario.buildings_path.empty())
  {
    const std::string& path = scenario.buildings_path;
    const std::string ext = lowerExtension(path);
    if (ext == ".bt" || ext == ".ot")
    {
      tree = readOctomapFile(path);
      timer.lap("read octomap");
      if (const std::string problem = columnRasterProblem(g, tree->getResolution()); !have_heights && !problem.empty())
        throw ScenarioError(path + ": " + problem + " for the grid of " + scenario.file);
      const double low = lowestOccupiedZ(*tree);
      w.ground_z_ = std::isnan(params.ground_z_m) ? (std::isnan(low) ? 0.0 : low) : params.ground_z_m;
    }
    else
    {
      ColumnRaster columns;
      if (ext == ".osm" || ext == ".pbf")
      {
        if (!scenario.geo_origin)
          throw ScenarioError(scenario.directory + "/scenario.yaml: key 'geo_origin': required for .osm buildings");
        OsmParams op;
        op.geo_origin = *scenario.geo_origin;
        op.default_height_m = params.osm_default_height_m;
        op.level_height_m = params.osm_level_height_m;
        w.ground_z_ = std::isnan(params.ground_z_m) ? 0.0 : params.ground_z_m;
        op.ground_z = w.ground_z_;
        columns = columnsFromOsm(path, g, res_o, op);
        timer.lap("osm footprints");
      }
      else
      {
        double min_z = 0.0;
        columns = columnsFromMesh(path, g, res_o, min_z);
        w.ground_z_ = std::isnan(params.ground_z_m) ? min_z : params.ground_z_m;
        timer.lap("mesh import + rasterise");
      }
      if (std::none_of(columns.top.begin(), columns.top.end(), [](float t) { return std::isfinite(t); }))
        w.warnings_.push_back(path + ": no roof of the building model lies inside the grid (only walls, or the "
                                     "model is outside grid.origin/size)");
      if (have_heights)
      {
        // SCENARIO_FORMAT.md: heights.csv wins; a disagreement is worth a warning, never a refusal.
        const std::size_t n = countDisagreements(columns, g, w.heights_, w.ground_z_, params);
        if (n > 0)
          w.warnings_.push_back(path + " and " + scenario.heights_path + " disagree on " + std::to_string(n) +
                                " of " + std::to_string(g.cellCount()) + " obstacle cells; heights.csv is used");
        timer.lap("compare with heights.csv");
      }
      if (params.build_octree || !have_heights)
      {
        tree = octreeFromColumns(columns, w.ground_z_);
        timer.lap("octree from " + std::string(ext == ".osm" || ext == ".pbf" ? "footprints" : "mesh"));
      }
    }
    if (!have_heights)
    {
      w.heights_ = projectOctomap(*tree, g, w.ground_z_, params.projection_min_cover);
      timer.lap("project octree");
    }
  }
  else
  {
    w.ground_z_ = std::isnan(params.ground_z_m) ? 0.0 : params.ground_z_m;
    if (params.build_octree)
    {
      tree = octreeFromColumns(columnsFromHeights(g, w.heights_, res_o, w.ground_z_), w.ground_z_);
      timer.lap("octree from heights");
    }
  }
  if (params.build_octree && tree)
    w.octree_ = std::shared_ptr<const octomap::OcTree>(std::move(tree));

  w.obstacle_.resize(w.heights_.size());
  for (std::size_t k = 0; k < w.heights_.size(); ++k)
    w.obstacle_[k] = w.heights_[k] > params.obstacle_min_height_m ? 1 : 0;
  w.finish();
  if (w.feasible_.empty())
    throw ScenarioError(scenario.directory + ": no free cell in the grid (every cell is a building)");
  return w;
}

bool WorldModel::fromOctomap(const octomap::OcTree& tree, const GridGeometry& geometry, const WorldParams& params,
                             WorldModel& out)
{
  if (geometry.nx <= 0 || geometry.ny <= 0 || !(geometry.resolution > 0.0) ||
      !(params.projection_min_cover > 0.0 && params.projection_min_cover <= 1.0) ||
      !columnRasterProblem(geometry, tree.getResolution()).empty())
    return false;
  WorldModel w;
  w.scenario_.name = "octomap";
  w.scenario_.grid = geometry;
  w.params_ = params;
  StageTimer timer(w.timings_);
  const double low = lowestOccupiedZ(tree);
  w.ground_z_ = std::isnan(params.ground_z_m) ? (std::isnan(low) ? 0.0 : low) : params.ground_z_m;
  w.heights_ = projectOctomap(tree, geometry, w.ground_z_, params.projection_min_cover);
  timer.lap("project octree");
  w.obstacle_.resize(w.heights_.size());
  for (std::size_t k = 0; k < w.heights_.size(); ++k)
    w.obstacle_[k] = w.heights_[k] > params.obstacle_min_height_m ? 1 : 0;
  if (params.build_octree)
    w.octree_ = std::make_shared<const octomap::OcTree>(tree);
  w.finish();
  if (w.feasible_.empty())
    return false;
  out = std::move(w);
  return true;
}

void WorldModel::finish()
{
  const GridGeometry& g = scenario_.grid;
  StageTimer timer(timings_);
  feasible_ = FeasibleSet(g, obstacle_);
  building_count_ = countObstacleComponents(g, obstacle_);
  timer.lap("feasible set + components");

  const std::vector<double> raw =
      heightFeatureRaster(g, heights_, params_.height_feature, params_.height_feature_radius_m);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Cell& c : feasible_.cells())
  {
    lo = std::min(lo, raw[g.linear(c)]);
    hi = std::max(hi, raw[g.linear(c)]);
  }
  const double range = hi - lo;
  feature_raster_.assign(raw.size(), 0.0);
  if (range > 1e-12)
    for (std::size_t k = 0; k < raw.size(); ++k)
      feature_raster_[k] = std::clamp((raw[k] - lo) / range, 0.0, 1.0);
  timer.lap("height feature");

  auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>();
  // MRPT rounds each float extent to a multiple of the resolution, which can add a cell when the origin is not
  // one; snap the origin ourselves so both extents are exact multiples and nx, ny are kept.
  const double x0 = g.resolution * std::round(g.origin_x / g.resolution);
  const double y0 = g.resolution * std::round(g.origin_y / g.resolution);
  // MRPT keeps float extents: far from 0 with small cells they cannot tell the cells apart. Checked here, as MRPT's
  // own assertion would be (with a slow backtrace).
  const float fx0 = static_cast<float>(x0), fx1 = static_cast<float>(x0 + g.width());
  const float fy0 = static_cast<float>(y0), fy1 = static_cast<float>(y0 + g.height());
  const float fres = static_cast<float>(g.resolution);
  if (!(fx1 > fx0 && fy1 > fy0) || std::lround((fx1 - fx0) / fres) != g.nx || std::lround((fy1 - fy0) / fres) != g.ny)
    throw ScenarioError(scenario_.file + ": key 'grid': " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
                        " cells of " + std::to_string(g.resolution) + " m at origin (" + std::to_string(g.origin_x) +
                        ", " + std::to_string(g.origin_y) + ") do not fit MRPT's float grid extents");
  try
  {
    grid->setSize(static_cast<float>(x0), static_cast<float>(x0 + g.width()), static_cast<float>(y0),
                  static_cast<float>(y0 + g.height()), static_cast<float>(g.resolution), 1.0f);
  }
  catch (const std::exception& e)  // MRPT's own checks, e.g. extents that float cannot tell apart far from 0
  {
    throw ScenarioError(scenario_.file + ": key 'grid': MRPT cannot make this grid: " + e.what());
  }
  if (static_cast<int>(grid->getSizeX()) != g.nx || static_cast<int>(grid->getSizeY()) != g.ny)
    throw ScenarioError(scenario_.file + ": key 'grid': MRPT grid is " + std::to_string(grid->getSizeX()) + " x " +
                             std::to_string(grid->getSizeY()) + " cells, expected " + std::to_string(g.nx) + " x " +
                             std::to_string(g.ny));
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      grid->setCell(i, j, obstacle_[static_cast<std::size_t>(j) * g.nx + i] != 0 ? 0.0f : 1.0f);
  grid_ = std::move(grid);
  timer.lap("mrpt grid");
}

double WorldModel::heightFeatureAt(const Cell& c) const
{
  if (!geometry().contains(c))
    throw std::out_of_range("WorldModel::heightFeatureAt: cell (" + std::to_string(c.i) + ", " +
                            std::to_string(c.j) + ") is outside the grid");
  return feature_raster_[geometry().linear(c)];
}

double WorldModel::featureLengthScale() const
{
  return std::max(geometry().width(), geometry().height());
}

Eigen::RowVector3d WorldModel::featuresOf(const Cell& c) const
{
  const double z = heightFeatureAt(c);  // throws outside the grid
  const GridGeometry& g = geometry();
  const double L = featureLengthScale();
  return Eigen::RowVector3d((g.centerX(c.i) - g.origin_x) / L, (g.centerY(c.j) - g.origin_y) / L, z);
}

Eigen::MatrixXd WorldModel::gpFeatures() const
{
  Eigen::MatrixXd x(static_cast<Eigen::Index>(feasible_.size()), 3);
  for (std::size_t k = 0; k < feasible_.size(); ++k)
    x.row(static_cast<Eigen::Index>(k)) = featuresOf(feasible_.cell(k));
  return x;
}

double WorldModel::obstacleShare() const
{
  if (obstacle_.empty())
    return 0.0;
  std::size_t n = 0;
  for (auto o : obstacle_)
    n += o != 0 ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(obstacle_.size());
}

}  // namespace world
}  // namespace active_jammer_localization
