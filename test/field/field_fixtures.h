// SPDX-License-Identifier: BSD-3-Clause
// Small in-code fixtures for the field tests: grids, obstacle masks, temp files.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_FIELD_FIELD_FIXTURES_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_FIELD_FIELD_FIXTURES_H

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"
#include "test_support.h"

namespace ajl_field_test
{
namespace world = active_jammer_localization::world;

using ajl_test_support::TempDir;
using ajl_test_support::writeText;

/** 5 x 4 grid at 2 m with origin (-4, 10). */
inline world::GridGeometry smallGrid()
{
  world::GridGeometry g;
  g.resolution = 2.0;
  g.origin_x = -4.0;
  g.origin_y = 10.0;
  g.nx = 5;
  g.ny = 4;
  return g;
}

/** Obstacles at cells (2,1) and (3,2) of smallGrid(). */
inline std::vector<std::uint8_t> smallObstacles()
{
  std::vector<std::uint8_t> o(20, 0);
  o[1 * 5 + 2] = 1;
  o[2 * 5 + 3] = 1;
  return o;
}

/** A field.csv text for smallGrid(): value = -50 - i - 10 j, nan in smallObstacles(). */
inline std::string smallFieldCsv()
{
  const world::GridGeometry g = smallGrid();
  const std::vector<std::uint8_t> o = smallObstacles();
  std::string s = "x,y,rss_dbm\n";
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
    {
      s += std::to_string(g.centerX(i)) + "," + std::to_string(g.centerY(j)) + ",";
      s += o[j * g.nx + i] ? std::string("nan") : std::to_string(-50.0 - i - 10.0 * j);
      s += "\n";
    }
  return s;
}

}  // namespace ajl_field_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_FIELD_FIELD_FIXTURES_H
