// SPDX-License-Identifier: BSD-3-Clause
// ajl_map_info: load an ajl-scenario/1 scenario, print its map summary and per-stage load times, and optionally
// write the obstacle grid and the height raster as PNG. ROS-free; exits 2 on a bad command line, 1 when the
// scenario cannot be loaded, with a message naming the flag or the file.
#include <mrpt/img/CImage.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/world/world_model.h"

namespace world = active_jammer_localization::world;

namespace
{
/** Image row 0 is the top: flip j so that +y (north) points up. */
void writePng(const std::string& path, const world::GridGeometry& g, const std::vector<std::uint8_t>& gray)
{
  mrpt::img::CImage img(g.nx, g.ny, mrpt::img::CH_GRAY);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      *img(i, g.ny - 1 - j) = gray[static_cast<std::size_t>(j) * g.nx + i];
  if (!img.saveToFile(path))
    throw std::runtime_error(path + ": cannot write PNG");
}

int run(const std::vector<std::string>& args)
{
  namespace po = boost::program_options;
  namespace cli = active_jammer_localization::cli;
  std::string scenario, png_grid, png_heights, feature;
  world::WorldParams params;
  cli::CommandLine cl("ajl_map_info --scenario DIR_OR_YAML [options]",
                     "Prints grid size, obstacle share, |F|, buildings, height range and the time of each load stage;\n"
                     "optionally writes the obstacle grid and the height raster as PNG.");
  cl.options().add_options()
      ("scenario", po::value<std::string>(&scenario)->value_name("DIR_OR_YAML"), "scenario to load (required)")
      ("png-grid", po::value<std::string>(&png_grid)->value_name("FILE"),
       "write the obstacle grid as PNG (black obstacle, grey free outside F, white F)")
      ("png-heights", po::value<std::string>(&png_heights)->value_name("FILE"), "write the height raster as PNG")
      ("height-feature", po::value<std::string>(&feature)->default_value("max")->value_name("max|blur|literal")
                             ->notifier(cli::oneOf("--height-feature", {"max", "blur", "literal"})),
       "GP height feature of free cells")
      ("feature-radius", po::value<double>(&params.height_feature_radius_m)
                             ->default_value(params.height_feature_radius_m)->value_name("M")
                             ->notifier(cli::atLeast("--feature-radius", 0.0)),
       "radius of the height feature [m]")
      ("octree-resolution", po::value<double>(&params.octree_resolution_m)
                                ->default_value(params.octree_resolution_m)->value_name("M")
                                ->notifier(cli::atLeast("--octree-resolution", 0.0)),
       "OctoMap voxel size [m]; 0 = half the grid resolution")
      ("min-cover", po::value<double>(&params.projection_min_cover)
                        ->default_value(params.projection_min_cover)->value_name("SHARE")
                        ->notifier(cli::inRange("--min-cover", 0.0, 1.0)),
       "share of a cell a building must cover to make it an obstacle")
      ("no-octree", "do not build the OctoMap");
  po::variables_map vm;
  if (!cl.parse(args, std::cout, vm))
    return cli::kExitOk;
  if (scenario.empty())
    throw cli::UsageError("--scenario is required");
  if (vm.count("no-octree"))
    params.build_octree = false;
  params.height_feature = feature == "blur"      ? world::HeightFeature::Blurred
                          : feature == "literal" ? world::HeightFeature::Literal
                                                 : world::HeightFeature::NeighbourhoodMax;

  const auto t0 = std::chrono::steady_clock::now();
  const world::WorldModel w = world::WorldModel::load(scenario, params);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const world::GridGeometry& g = w.geometry();
  const auto& h = w.heights();
  float hmin = std::numeric_limits<float>::infinity(), hmax = 0.0f;
  for (std::size_t k = 0; k < h.size(); ++k)
    if (w.obstacleMask()[k] != 0)
    {
      hmin = std::min(hmin, h[k]);
      hmax = std::max(hmax, h[k]);
    }
  if (w.buildingCount() == 0)
    hmin = hmax = 0.0f;

  std::printf("scenario        %s (%s)\n", w.scenario().name.c_str(), w.scenario().directory.c_str());
  std::printf("grid            %d x %d cells, %.3g m/cell, %.1f m x %.1f m, origin (%.3f, %.3f)\n", g.nx, g.ny,
              g.resolution, g.width(), g.height(), g.origin_x, g.origin_y);
  std::printf("obstacles       %.2f %% of %zu cells\n", 100.0 * w.obstacleShare(), g.cellCount());
  const std::size_t free_cells =
      static_cast<std::size_t>(std::count(w.obstacleMask().begin(), w.obstacleMask().end(), std::uint8_t{0}));
  std::printf("feasible |F|    %zu cells (%d free components, %zu free cells outside F)\n", w.feasibleSet().size(),
              w.feasibleSet().componentCount(), free_cells - w.feasibleSet().size());
  std::printf("buildings       %d connected obstacle components\n", w.buildingCount());
  std::printf("height range    %.2f .. %.2f m on obstacle cells\n", hmin, hmax);
  if (w.octree())
    std::printf("octree          %.3g m voxels, %zu leaves, ground z %.2f m\n", w.octree()->getResolution(),
                w.octree()->getNumLeafNodes(), w.groundZ());
  std::printf("sources         heights: %s\n                buildings: %s\n",
              w.scenario().heights_path.empty() ? "-" : w.scenario().heights_path.c_str(),
              w.scenario().buildings_path.empty() ? "-" : w.scenario().buildings_path.c_str());
  for (const auto& msg : w.warnings())
    std::printf("warning         %s\n", msg.c_str());
  std::printf("load stages [s]\n");
  for (const auto& st : w.stageTimings())
    std::printf("  %-28s %8.3f\n", st.first.c_str(), st.second);
  std::printf("  %-28s %8.3f\n", "total", total);

  if (!png_grid.empty())
  {
    std::vector<std::uint8_t> gray(g.cellCount());
    const auto& raster = w.feasibleSet().indexRaster();
    for (std::size_t k = 0; k < gray.size(); ++k)  // black: obstacle, grey: free but not in F, white: F
      gray[k] = w.obstacleMask()[k] != 0 ? 0 : (raster[k] >= 0 ? 255 : 128);
    writePng(png_grid, g, gray);
    std::printf("wrote           %s\n", png_grid.c_str());
  }
  if (!png_heights.empty())
  {
    std::vector<std::uint8_t> gray(g.cellCount());
    const float scale = hmax > 0.0f ? 255.0f / hmax : 0.0f;
    for (std::size_t k = 0; k < gray.size(); ++k)
      gray[k] = static_cast<std::uint8_t>(std::clamp(h[k] * scale, 0.0f, 255.0f));
    writePng(png_heights, g, gray);
    std::printf("wrote           %s (white = %.1f m)\n", png_heights.c_str(), hmax);
  }
  return cli::kExitOk;
}
}  // namespace

int main(int argc, char** argv)
{
  namespace cli = active_jammer_localization::cli;
  return cli::run("ajl_map_info", std::cerr, [&] { return run(cli::arguments(argc, argv)); });
}
