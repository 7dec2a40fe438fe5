// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <stdexcept>

#include "active_jammer_localization/world/feasible_set.h"

using active_jammer_localization::world::Cell;
using active_jammer_localization::world::FeasibleSet;
using active_jammer_localization::world::GridGeometry;

namespace
{
GridGeometry makeGeometry(int nx, int ny)
{
  GridGeometry g;
  g.nx = nx;
  g.ny = ny;
  g.resolution = 2.0;
  return g;
}
}  // namespace

TEST(FeasibleSet, OpenGridIsAllFeasibleInRasterOrder)
{
  const GridGeometry g = makeGeometry(4, 3);
  const FeasibleSet f(g, std::vector<std::uint8_t>(12, 0));
  ASSERT_EQ(f.size(), 12u);
  EXPECT_EQ(f.componentCount(), 1);
  for (std::size_t k = 0; k < f.size(); ++k)
    EXPECT_EQ(f.indexOf(f.cell(k)), static_cast<int>(k));
  EXPECT_EQ(f.cell(5), (Cell{1, 1}));
}

TEST(FeasibleSet, EnclosedCourtyardIsExcluded)
{
  // 7x7 grid, a ring building around the centre cell (3,3): the courtyard has no street access.
  const GridGeometry g = makeGeometry(7, 7);
  std::vector<std::uint8_t> obstacle(49, 0);
  for (int j = 2; j <= 4; ++j)
    for (int i = 2; i <= 4; ++i)
      if (!(i == 3 && j == 3))
        obstacle[g.linear(Cell{i, j})] = 1;
  const FeasibleSet f(g, obstacle);
  EXPECT_EQ(f.componentCount(), 2);
  EXPECT_EQ(f.size(), 49u - 8u - 1u);
  EXPECT_FALSE(f.contains(Cell{3, 3}));
  EXPECT_TRUE(f.contains(Cell{0, 0}));
  EXPECT_FALSE(f.contains(Cell{2, 2}));
  EXPECT_EQ(f.indexOf(Cell{-1, 0}), -1);
}

TEST(FeasibleSet, DiagonalGapDoesNotConnect)
{
  // Two free regions touching only at a corner: no corner cutting, so they are separate components.
  const GridGeometry g = makeGeometry(4, 4);
  std::vector<std::uint8_t> obstacle = {0, 0, 1, 1,  //
                                        0, 0, 1, 1,  //
                                        1, 1, 0, 0,  //
                                        1, 1, 0, 0};
  const FeasibleSet f(g, obstacle);
  EXPECT_EQ(f.componentCount(), 2);
  EXPECT_EQ(f.size(), 4u);
}

TEST(FeasibleSet, WrongMaskSizeThrows)
{
  EXPECT_THROW(FeasibleSet(makeGeometry(3, 3), std::vector<std::uint8_t>(8, 0)), std::invalid_argument);
}

TEST(FeasibleSet, NearestIndexFindsClosestFeasibleCell)
{
  const GridGeometry g = makeGeometry(5, 1);
  const FeasibleSet f(g, {0, 1, 1, 1, 1});
  EXPECT_EQ(f.nearestIndex(Cell{4, 0}), 0);
  EXPECT_EQ(FeasibleSet().nearestIndex(Cell{0, 0}), -1);
}
