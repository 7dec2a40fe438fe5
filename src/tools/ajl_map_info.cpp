// SPDX-License-Identifier: BSD-3-Clause
// ajl_map_info: load an ajl-scenario/1 scenario, print its map summary and per-stage load times, and optionally
// write the obstacle grid and the height raster as PNG. ROS-free; exits 1 with a clear message on bad input.
#include <mrpt/img/CImage.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "active_jammer_localization/world/world_model.h"

namespace world = active_jammer_localization::world;

namespace
{
void usage(std::FILE* out)
{
  std::fprintf(out,
               "usage: ajl_map_info --scenario DIR_OR_YAML [--png-grid FILE] [--png-heights FILE]\n"
               "                    [--height-feature max|blur|literal] [--feature-radius M]\n"
               "                    [--octree-resolution M] [--min-cover SHARE] [--no-octree]\n"
               "Prints grid size, obstacle share, |F|, buildings, height range and the time of each load stage.\n");
}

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

double parseDouble(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0')
    throw std::invalid_argument(flag + ": expected a number, got '" + text + "'");
  return v;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string scenario, png_grid, png_heights;
  world::WorldParams params;
  try
  {
    for (int k = 1; k < argc; ++k)
    {
      const std::string a = argv[k];
      auto value = [&]() -> const char* {
        if (k + 1 >= argc)
          throw std::invalid_argument(a + ": missing value");
        return argv[++k];
      };
      if (a == "--scenario")
        scenario = value();
      else if (a == "--png-grid")
        png_grid = value();
      else if (a == "--png-heights")
        png_heights = value();
      else if (a == "--height-feature")
      {
        const std::string f = value();
        if (f == "max")
          params.height_feature = world::HeightFeature::NeighbourhoodMax;
        else if (f == "blur")
          params.height_feature = world::HeightFeature::Blurred;
        else if (f == "literal")
          params.height_feature = world::HeightFeature::Literal;
        else
          throw std::invalid_argument("--height-feature: expected max, blur or literal, got '" + f + "'");
      }
      else if (a == "--feature-radius")
        params.height_feature_radius_m = parseDouble(a, value());
      else if (a == "--min-cover")
        params.projection_min_cover = parseDouble(a, value());
      else if (a == "--octree-resolution")
        params.octree_resolution_m = parseDouble(a, value());
      else if (a == "--no-octree")
        params.build_octree = false;
      else if (a == "-h" || a == "--help")
      {
        usage(stdout);
        return 0;
      }
      else
        throw std::invalid_argument("unknown argument '" + a + "'");
    }
    if (scenario.empty())
      throw std::invalid_argument("--scenario is required");
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "ajl_map_info: %s\n", e.what());
    usage(stderr);
    return 2;
  }

  try
  {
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
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "ajl_map_info: %s\n", e.what());
    return 1;
  }
  return 0;
}
