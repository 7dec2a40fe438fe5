// SPDX-License-Identifier: BSD-3-Clause
// Writers for the small scenarios the world tests build at run time (in a fresh temp directory).
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_WORLD_SCENARIO_FIXTURES_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_WORLD_SCENARIO_FIXTURES_H

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"
#include "active_jammer_localization/world/raster_csv.h"

namespace ajl_test
{
namespace world = active_jammer_localization::world;

/** A temporary directory removed on destruction. */
class TempDir
{
public:
  TempDir()
  {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ajl_world_XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
  std::string path_;
};

inline void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
}

/** Axis-aligned box building [m]. */
struct Box
{
  double x0, y0, x1, y1, z0, z1;
};

/** Per-cell heights of boxes sampled at the cell centres (what a generator would write to heights.csv). */
inline std::vector<double> boxHeights(const world::GridGeometry& g, const std::vector<Box>& boxes)
{
  std::vector<double> h(g.cellCount(), 0.0);
  for (std::size_t k = 0; k < h.size(); ++k)
  {
    const world::Cell c = g.cellOfLinear(k);
    const double x = g.centerX(c.i), y = g.centerY(c.j);
    for (const Box& b : boxes)
      if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1)
        h[k] = std::max(h[k], b.z1 - b.z0);
  }
  return h;
}

/** Closed box meshes, 12 triangles each (with bottoms), as ASCII PLY or OBJ. */
inline void writeBoxMesh(const std::string& path, const std::vector<Box>& boxes, bool obj)
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  for (const Box& b : boxes)
  {
    const int o = static_cast<int>(v.size());
    for (int k = 0; k < 8; ++k)
      v.push_back({(k & 1) ? b.x1 : b.x0, (k & 2) ? b.y1 : b.y0, (k & 4) ? b.z1 : b.z0});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
    {
      f.push_back({o + q[0], o + q[1], o + q[2]});
      f.push_back({o + q[0], o + q[2], o + q[3]});
    }
  }
  std::ofstream out(path);
  out.precision(10);
  if (obj)
  {
    for (const auto& p : v)
      out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const auto& t : f)
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    return;
  }
  out << "ply\nformat ascii 1.0\nelement vertex " << v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : v)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : f)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

/** scenario.yaml text for a grid, with extra lines (buildings:, heights:, ...) appended verbatim. */
inline std::string scenarioYaml(const world::GridGeometry& g, const std::string& extra)
{
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "format: ajl-scenario/1\nname: test\nframe_id: map\ngrid:\n  resolution: %.6g\n  origin: [%.6g, %.6g]\n"
                "  size: [%d, %d]\n",
                g.resolution, g.origin_x, g.origin_y, g.nx, g.ny);
  return std::string(buf) + extra;
}

/** A complete heights-only scenario in dir. */
inline void writeHeightsScenario(const std::string& dir, const world::GridGeometry& g, const std::vector<double>& h,
                                 const std::string& extra = "")
{
  world::writeRasterCsv(dir + "/heights.csv", g, "height_m", h);
  writeText(dir + "/scenario.yaml", scenarioYaml(g, "heights: heights.csv\n" + extra));
}

inline world::GridGeometry grid(int nx, int ny, double res = 2.0, double ox = 0.0, double oy = 0.0)
{
  world::GridGeometry g;
  g.nx = nx;
  g.ny = ny;
  g.resolution = res;
  g.origin_x = ox;
  g.origin_y = oy;
  return g;
}

}  // namespace ajl_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_WORLD_SCENARIO_FIXTURES_H
