// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <stdexcept>

#include "active_jammer_localization/world/height_feature.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;

namespace
{
/** 11 x 11 grid of 2 m with one 30 m tower in the centre cell (5,5). */
std::vector<float> tower(const world::GridGeometry& g)
{
  std::vector<float> h(g.cellCount(), 0.0f);
  h[g.linear({5, 5})] = 30.0f;
  return h;
}
}  // namespace

TEST(HeightFeature, NeighbourhoodMaxCoversTheDiscOnly)
{
  const auto g = ajl_test::grid(11, 11);
  const auto f = world::heightFeatureRaster(g, tower(g), world::HeightFeature::NeighbourhoodMax, 4.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
    {
      const double d2 = 4.0 * ((i - 5) * (i - 5) + (j - 5) * (j - 5));  // [m^2]
      EXPECT_DOUBLE_EQ(f[g.linear({i, j})], d2 <= 16.0 ? 30.0 : 0.0) << i << "," << j;
    }
}

TEST(HeightFeature, LiteralIsTheHeightRaster)
{
  const auto g = ajl_test::grid(11, 11);
  const auto f = world::heightFeatureRaster(g, tower(g), world::HeightFeature::Literal, 10.0);
  EXPECT_DOUBLE_EQ(f[g.linear({5, 5})], 30.0);
  EXPECT_DOUBLE_EQ(f[g.linear({5, 6})], 0.0);
}

TEST(HeightFeature, BlurIsSymmetricDecreasingAndPositiveNearTheTower)
{
  const auto g = ajl_test::grid(11, 11);
  const auto f = world::heightFeatureRaster(g, tower(g), world::HeightFeature::Blurred, 8.0);
  EXPECT_GT(f[g.linear({5, 6})], 0.0);
  EXPECT_NEAR(f[g.linear({5, 6})], f[g.linear({6, 5})], 1e-12);
  EXPECT_NEAR(f[g.linear({4, 5})], f[g.linear({6, 5})], 1e-12);
  EXPECT_GT(f[g.linear({5, 5})], f[g.linear({5, 6})]);
  EXPECT_GT(f[g.linear({5, 6})], f[g.linear({5, 8})]);
  EXPECT_LT(f[g.linear({5, 5})], 30.0);
}

TEST(HeightFeature, BadInputThrows)
{
  const auto g = ajl_test::grid(3, 3);
  EXPECT_THROW(world::heightFeatureRaster(g, std::vector<float>(8), world::HeightFeature::Literal, 1.0),
               std::invalid_argument);
  EXPECT_THROW(world::heightFeatureRaster(g, std::vector<float>(9), world::HeightFeature::Blurred, -1.0),
               std::invalid_argument);
}
