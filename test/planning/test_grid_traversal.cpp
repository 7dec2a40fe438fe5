// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "active_jammer_localization/planning/grid_traversal.h"

using active_jammer_localization::planning::GridTraversal;
namespace world = active_jammer_localization::world;

namespace
{
world::GridGeometry geometry()
{
  world::GridGeometry g;
  g.resolution = 2.0;
  g.origin_x = -10.0;
  g.origin_y = 4.0;
  g.nx = 20;
  g.ny = 20;
  return g;
}

std::vector<world::Cell> walk(const world::GridGeometry& g, double x1, double y1, double x2, double y2)
{
  GridTraversal w(g, x1, y1, x2, y2);
  std::vector<world::Cell> cells{w.cell()};
  while (!w.done())
  {
    w.next();
    cells.push_back(w.cell());
  }
  return cells;
}
}  // namespace

TEST(GridTraversal, WalksTheTouchedCellsInOrder)
{
  const world::GridGeometry g = geometry();
  // Horizontal inside row 0: one cell after the other.
  const auto row = walk(g, g.centerX(1), g.centerY(0), g.centerX(4), g.centerY(0));
  ASSERT_EQ(row.size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(row[k], (world::Cell{1 + k, 0}));
  // Between diagonal cell centres: one diagonal step per cell, through the corners.
  GridTraversal d(g, g.centerX(2), g.centerY(2), g.centerX(5), g.centerY(5));
  int steps = 0;
  while (!d.done())
  {
    d.next();
    EXPECT_TRUE(d.diagonal());
    ++steps;
  }
  EXPECT_EQ(steps, 3);
  EXPECT_TRUE(d.reachedEnd());
  EXPECT_EQ(d.cell(), (world::Cell{5, 5}));
  // Backwards along a shallow slope (cell units: from (5.5, 3.2) to (1.5, 1.9)).
  const auto back = walk(g, -10.0 + 11.0, 4.0 + 6.4, -10.0 + 3.0, 4.0 + 3.8);
  EXPECT_EQ(back.front(), (world::Cell{5, 3}));
  EXPECT_EQ(back.back(), (world::Cell{1, 1}));
}

TEST(GridTraversal, StepsAreNeighboursAndEnterAtIncreasingT)
{
  const world::GridGeometry g = geometry();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(g.origin_x, g.origin_x + g.width());
  std::uniform_real_distribution<double> y(g.origin_y, g.origin_y + g.height());
  for (int trial = 0; trial < 500; ++trial)
  {
    const double x1 = x(rng), y1 = y(rng), x2 = x(rng), y2 = y(rng);
    GridTraversal w(g, x1, y1, x2, y2);
    EXPECT_EQ(w.cell(), g.cellAt(x1, y1));
    EXPECT_EQ(w.endCell(), g.cellAt(x2, y2));
    double last_t = 0.0;
    int steps = 0;
    while (!w.done())
    {
      const world::Cell from = w.cell();
      const double t = w.next();
      const int di = w.cell().i - from.i, dj = w.cell().j - from.j;
      EXPECT_LE(std::abs(di) + std::abs(dj), w.diagonal() ? 2 : 1);
      EXPECT_GE(t, last_t - 1e-12);
      EXPECT_LE(t, 1.0 + 1e-9);
      // The entry point lies on the boundary of the new cell.
      const double px = x1 + t * (x2 - x1), py = y1 + t * (y2 - y1);
      const world::Cell c = w.cell();
      EXPECT_GE(px, g.origin_x + c.i * g.resolution - 1e-6);
      EXPECT_LE(px, g.origin_x + (c.i + 1) * g.resolution + 1e-6);
      EXPECT_GE(py, g.origin_y + c.j * g.resolution - 1e-6);
      EXPECT_LE(py, g.origin_y + (c.j + 1) * g.resolution + 1e-6);
      last_t = t;
      ++steps;
    }
    EXPECT_TRUE(w.reachedEnd());
    // Manhattan distance in cells, minus one per corner crossing.
    const world::Cell a = g.cellAt(x1, y1), b = g.cellAt(x2, y2);
    EXPECT_LE(steps, std::abs(a.i - b.i) + std::abs(a.j - b.j));
  }
}

TEST(GridTraversal, ZeroLengthSegmentIsDone)
{
  const world::GridGeometry g = geometry();
  GridTraversal w(g, 0.3, 9.1, 0.3, 9.1);
  EXPECT_TRUE(w.done());
  EXPECT_TRUE(w.reachedEnd());
}
