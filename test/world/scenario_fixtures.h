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
#include "test_support.h"
#include "active_jammer_localization/world/raster_csv.h"

namespace ajl_test
{
namespace world = active_jammer_localization::world;

using ajl_test_support::TempDir;
using ajl_test_support::writeText;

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

/**
 * OpenStreetMap XML around lat 0, lon 0 (1e-4 deg ~ 11.1 m): way 1, a 4-level block at ~2..11 m; relation 10,
 * a 20 m ring at ~22..56 m with an inner courtyard at ~33..44 m.
 */
inline std::string osmTwoBuildings()
{
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="test">
  <node id="1" lat="0.00002" lon="0.00002" version="1"/>
  <node id="2" lat="0.00002" lon="0.00010" version="1"/>
  <node id="3" lat="0.00010" lon="0.00010" version="1"/>
  <node id="4" lat="0.00010" lon="0.00002" version="1"/>
  <node id="11" lat="0.00020" lon="0.00020" version="1"/>
  <node id="12" lat="0.00020" lon="0.00050" version="1"/>
  <node id="13" lat="0.00050" lon="0.00050" version="1"/>
  <node id="14" lat="0.00050" lon="0.00020" version="1"/>
  <node id="21" lat="0.00030" lon="0.00030" version="1"/>
  <node id="22" lat="0.00030" lon="0.00040" version="1"/>
  <node id="23" lat="0.00040" lon="0.00040" version="1"/>
  <node id="24" lat="0.00040" lon="0.00030" version="1"/>
  <way id="1" version="1"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/><tag k="building:levels" v="4"/></way>
  <way id="2" version="1"><nd ref="11"/><nd ref="12"/><nd ref="13"/><nd ref="14"/><nd ref="11"/></way>
  <way id="3" version="1"><nd ref="21"/><nd ref="22"/><nd ref="23"/><nd ref="24"/><nd ref="21"/></way>
  <relation id="10" version="1"><member type="way" ref="2" role="outer"/><member type="way" ref="3" role="inner"/>
    <tag k="type" v="multipolygon"/><tag k="building" v="yes"/><tag k="height" v="20 m"/></relation>
</osm>
)";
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
